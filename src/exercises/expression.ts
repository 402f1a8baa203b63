/**
 * A typed matrix expression, read the way a lecture writes it: `[R, p0 - R*p0; 0, 1]` (blocks, with a
 * 0 standing for the zero block its place needs), `R'`, `R^T`, `transpose(R)`, `inv(M)`, `M^-1`,
 * `(1/s)*R'`, implicit products (`2 R p0`), and `c = (p1 + p2 + p3)/3; [R, c - R*c; 0, 1]`; as typed from
 * a page or MATLAB too: `−`, `×`, `·`, `Rᵀ`, `M⁻¹`, `eye(3)`, `zeros(3, 1)`, `[1 0 0; 0 1 0; 0 0 1]`.
 * mathjs parses (only its parser is bundled); the evaluation is ours, over the exercise's symbols
 * only: no other name, function or node type is run, and every problem is a message, never a throw.
 */
import { create, parseDependencies, type MathNode } from 'mathjs';
import type { Lang } from './types';

// the dependencies object is always defined; mathjs types it as possibly undefined
const { parse } = create({ parseDependencies: parseDependencies! });

/** A scalar, or a rows × cols matrix stored row by row (a vector is a column: 3 × 1). */
export type Value = number | { readonly rows: number; readonly cols: number; readonly data: readonly number[] };
type Matrix = Exclude<Value, number>;

export const matrix = (rows: number, cols: number, data: readonly number[]): Matrix => ({ rows, cols, data });
export const column = (v: readonly number[]): Matrix => matrix(v.length, 1, v);
const identity = (n: number): Matrix =>
  matrix(
    n,
    n,
    Array.from({ length: n * n }, (_, k) => (k % (n + 1) === 0 ? 1 : 0)),
  );
/** The symbol I of the hints' T(v) = [I, v; 0, 1]. */
export const IDENTITY3 = identity(3);

/** What an exercise forbids: inverting a matrix of this size (the statement asks for Rᵀ instead). */
export interface Options {
  readonly noInverseOf?: number;
}

type Problem =
  | { readonly key: 'syntax'; readonly char: number }
  | { readonly key: 'unknownName'; readonly name: string; readonly known: string }
  | { readonly key: 'unknownFunction'; readonly name: string }
  | { readonly key: 'unsupported'; readonly what: string }
  | { readonly key: 'shapes'; readonly op: string; readonly a: string; readonly b: string }
  | { readonly key: 'singular' }
  | { readonly key: 'noInverse'; readonly size: number }
  | { readonly key: 'divideByMatrix'; readonly shape: string }
  | { readonly key: 'size'; readonly name: string }
  | { readonly key: 'blocks' }
  | { readonly key: 'rowLengths' }
  | { readonly key: 'reassigned'; readonly name: string }
  | { readonly key: 'result'; readonly shape: string; readonly expected: string };

class ExpressionError extends Error {
  constructor(readonly problem: Problem) {
    super(problem.key);
  }
}
const fail = (problem: Problem): never => {
  throw new ExpressionError(problem);
};

const shape = (v: Value) => (typeof v === 'number' ? 'number' : `${v.rows}×${v.cols}`);
const at = (m: Matrix, i: number, j: number) => m.data[i * m.cols + j]!;

function transpose(v: Value): Value {
  if (typeof v === 'number') return v;
  return matrix(
    v.cols,
    v.rows,
    Array.from({ length: v.data.length }, (_, k) => at(v, k % v.rows, Math.floor(k / v.rows))),
  );
}

/** A 1 × 1 product (p' q) is a number. */
const simplify = (m: Matrix): Value => (m.rows === 1 && m.cols === 1 ? m.data[0]! : m);

function add(a: Value, b: Value, sign: 1 | -1, op: string): Value {
  if (typeof a === 'number' && typeof b === 'number') return a + sign * b;
  if (typeof a === 'number' || typeof b === 'number' || a.rows !== b.rows || a.cols !== b.cols)
    return fail({ key: 'shapes', op, a: shape(a), b: shape(b) });
  return matrix(
    a.rows,
    a.cols,
    a.data.map((x, k) => x + sign * b.data[k]!),
  );
}

function multiply(a: Value, b: Value): Value {
  if (typeof a === 'number')
    return typeof b === 'number'
      ? a * b
      : matrix(
          b.rows,
          b.cols,
          b.data.map((x) => a * x),
        );
  if (typeof b === 'number')
    return matrix(
      a.rows,
      a.cols,
      a.data.map((x) => x * b),
    );
  if (a.cols !== b.rows) return fail({ key: 'shapes', op: '*', a: shape(a), b: shape(b) });
  const data = Array.from({ length: a.rows * b.cols }, (_, k) => {
    const i = Math.floor(k / b.cols),
      j = k % b.cols;
    let sum = 0;
    for (let l = 0; l < a.cols; l++) sum += at(a, i, l) * at(b, l, j);
    return sum;
  });
  return simplify(matrix(a.rows, b.cols, data));
}

/** Gauss–Jordan with partial pivoting. */
function inverse(v: Value, options: Options): Value {
  if (typeof v === 'number') return v === 0 ? fail({ key: 'singular' }) : 1 / v;
  if (v.rows !== v.cols) return fail({ key: 'shapes', op: 'inv', a: shape(v), b: '' });
  if (v.rows === options.noInverseOf) return fail({ key: 'noInverse', size: v.rows });
  const n = v.rows;
  const a = Array.from({ length: n }, (_, i) => [
    ...v.data.slice(i * n, i * n + n),
    ...Array.from({ length: n }, (_, j) => (i === j ? 1 : 0)),
  ]);
  const scale = Math.max(...v.data.map(Math.abs));
  for (let c = 0; c < n; c++) {
    let p = c;
    for (let r = c + 1; r < n; r++) if (Math.abs(a[r]![c]!) > Math.abs(a[p]![c]!)) p = r;
    if (!(Math.abs(a[p]![c]!) > 1e-12 * scale)) return fail({ key: 'singular' });
    [a[c], a[p]] = [a[p]!, a[c]!];
    const pivot = a[c]![c]!;
    a[c] = a[c]!.map((x) => x / pivot);
    for (let r = 0; r < n; r++) {
      if (r === c) continue;
      const f = a[r]![c]!;
      a[r] = a[r]!.map((x, j) => x - f * a[c]![j]!);
    }
  }
  return matrix(
    n,
    n,
    a.flatMap((row) => row.slice(n)),
  );
}

function power(base: Value, exponent: MathNode, scope: Scope, options: Options): Value {
  if (exponent.type === 'SymbolNode' && (exponent as unknown as { name: string }).name === 'T' && !scope.has('T'))
    return transpose(base);
  const e = evaluate(exponent, scope, options);
  if (typeof base === 'number' && typeof e === 'number') return base ** e;
  if (typeof base !== 'number' && typeof e === 'number' && Number.isInteger(e) && base.rows === base.cols) {
    if (e === -1) return inverse(base, options);
    if (e >= 1 && e <= 8) {
      let result: Value = base;
      for (let k = 1; k < e; k++) result = multiply(result, base);
      return result;
    }
  }
  return fail({ key: 'shapes', op: '^', a: shape(base), b: shape(e) });
}

const isZero = (v: Value) => v === 0;

/** `[A, b; 0, 1]`: rows of blocks; a 0 is the zero block of whatever size its row and column need. */
function blocks(rows: readonly (readonly Value[])[]): Value {
  const sameCount = rows.every((r) => r.length === rows[0]!.length);
  const width = (v: Value) => (typeof v === 'number' ? 1 : v.cols);
  const height = (v: Value) => (typeof v === 'number' ? 1 : v.rows);
  const colWidths = sameCount
    ? rows[0]!.map((_, j) =>
        Math.max(
          1,
          ...rows
            .map((r) => r[j]!)
            .filter((v) => !isZero(v))
            .map(width),
        ),
      )
    : null;
  const assembled = rows.map((row) => {
    const h = Math.max(1, ...row.filter((v) => !isZero(v)).map(height));
    const pieces = row.map((v, j) => {
      const w = colWidths ? colWidths[j]! : width(v);
      if (isZero(v)) return matrix(h, w, new Array<number>(h * w).fill(0));
      const m = typeof v === 'number' ? matrix(1, 1, [v]) : v;
      return m.rows === h && m.cols === w ? m : fail({ key: 'blocks' });
    });
    const cols = pieces.reduce((s, m) => s + m.cols, 0);
    const data: number[] = [];
    for (let i = 0; i < h; i++) for (const m of pieces) data.push(...m.data.slice(i * m.cols, i * m.cols + m.cols));
    return matrix(h, cols, data);
  });
  if (!assembled.every((m) => m.cols === assembled[0]!.cols)) return fail({ key: 'blocks' });
  return simplify(
    matrix(
      assembled.reduce((s, m) => s + m.rows, 0),
      assembled[0]!.cols,
      assembled.flatMap((m) => [...m.data]),
    ),
  );
}

type Scope = Map<string, Value>;
interface Node {
  readonly type: string;
  readonly name?: string;
  readonly fn?: string | Node;
  readonly op?: string;
  readonly args?: readonly MathNode[];
  readonly items?: readonly MathNode[];
  readonly content?: MathNode;
  readonly value?: unknown;
  readonly object?: MathNode;
  readonly blocks?: readonly { readonly node: MathNode }[];
}

/** A size typed as eye(3) or zeros(3, 1): a whole number from 1 to 4. */
const size = (v: Value, name: string): number =>
  typeof v === 'number' && Number.isInteger(v) && v >= 1 && v <= 4 ? v : fail({ key: 'size', name });
const FUNCTIONS: Readonly<Record<string, (args: readonly Value[], options: Options) => Value | undefined>> = {
  inv: (a, options) => (a.length === 1 ? inverse(a[0]!, options) : undefined),
  transpose: (a) => (a.length === 1 ? transpose(a[0]!) : undefined),
  // MATLAB's habits: eye(3), eye(3, 3), zeros(3, 1), zeros(3)
  eye: (a) =>
    a.length === 1 || (a.length === 2 && size(a[0]!, 'eye') === size(a[1]!, 'eye'))
      ? identity(size(a[0]!, 'eye'))
      : undefined,
  zeros: (a) => {
    if (a.length < 1 || a.length > 2) return undefined;
    const rows = size(a[0]!, 'zeros'),
      cols = size(a[a.length - 1]!, 'zeros');
    return simplify(matrix(rows, cols, new Array<number>(rows * cols).fill(0)));
  },
};
const BINARY: Readonly<Record<string, (a: Value, b: Value) => Value>> = {
  add: (a, b) => add(a, b, 1, '+'),
  subtract: (a, b) => add(a, b, -1, '−'),
  multiply,
  // 1/s R' is read 1/(s R'): an implicit product binds tighter than /
  divide: (a, b) =>
    typeof b === 'number'
      ? b === 0
        ? fail({ key: 'singular' })
        : multiply(a, 1 / b)
      : fail({ key: 'divideByMatrix', shape: shape(b) }),
};

function evaluate(mathNode: MathNode, scope: Scope, options: Options): Value {
  const node = mathNode as unknown as Node;
  switch (node.type) {
    case 'ConstantNode':
      return typeof node.value === 'number'
        ? node.value
        : fail({ key: 'unsupported', what: String(node.value).slice(0, 20) });
    case 'SymbolNode': {
      const value = scope.get(node.name!);
      return value ?? fail({ key: 'unknownName', name: node.name!.slice(0, 20), known: [...scope.keys()].join(', ') });
    }
    case 'ParenthesisNode':
      return evaluate(node.content!, scope, options);
    case 'OperatorNode': {
      const args = node.args!;
      const fn = node.fn as string;
      if (fn === 'unaryMinus') return multiply(-1, evaluate(args[0]!, scope, options));
      if (fn === 'unaryPlus') return evaluate(args[0]!, scope, options);
      if (fn === 'ctranspose' || fn === 'transpose') return transpose(evaluate(args[0]!, scope, options));
      if (fn === 'pow') return power(evaluate(args[0]!, scope, options), args[1]!, scope, options);
      const binary = BINARY[fn];
      return binary && args.length === 2
        ? binary(evaluate(args[0]!, scope, options), evaluate(args[1]!, scope, options))
        : fail({ key: 'unsupported', what: node.op ?? fn });
    }
    case 'FunctionNode': {
      const name = (node.fn as Node).name ?? '';
      const f = Object.hasOwn(FUNCTIONS, name) ? FUNCTIONS[name] : undefined;
      return (
        (f &&
          f(
            node.args!.map((x) => evaluate(x, scope, options)),
            options,
          )) ??
        fail({ key: 'unknownFunction', name: name.slice(0, 20) })
      );
    }
    case 'ArrayNode': {
      const items = node.items!;
      const rows = items.every((item) => item.type === 'ArrayNode')
        ? items.map((row) => ((row as unknown as Node).items ?? []).map((x) => evaluate(x, scope, options)))
        : [items.map((x) => evaluate(x, scope, options))];
      return rows.length === 0 || rows[0]!.length === 0 ? fail({ key: 'blocks' }) : blocks(rows);
    }
    case 'BlockNode': {
      let last: Value | null = null;
      const local = new Map(scope);
      for (const { node: statement } of node.blocks!) last = evaluate(statement, local, options);
      return last ?? fail({ key: 'blocks' });
    }
    case 'AssignmentNode': {
      const target = node.object as unknown as Node;
      if (target.type !== 'SymbolNode') return fail({ key: 'unsupported', what: '=' });
      if (scope.has(target.name!)) return fail({ key: 'reassigned', name: target.name! });
      const value = evaluate((node as unknown as { value: MathNode }).value, scope, options);
      scope.set(target.name!, value);
      return value;
    }
    default:
      return fail({ key: 'unsupported', what: node.type.replace(/Node$/, '') });
  }
}

/** A shape in French: a scalar is « nombre ». */
const shapeFr = (shape: string) => (shape === 'number' ? 'nombre' : shape);

const MESSAGES: Record<Lang, (p: Problem) => string> = {
  en: (p) => {
    switch (p.key) {
      case 'syntax':
        return `The expression cannot be read near character ${p.char}: check the brackets, commas and operators.`;
      case 'unknownName':
        return `Unknown name “${p.name}”: the expression may use ${p.known}.`;
      case 'unknownFunction':
        return `Unknown function “${p.name}”: use inv(…), transpose(…), ' or ^T.`;
      case 'unsupported':
        return `“${p.what}” is not part of these expressions: use + − * /, ', ^T, ^-1, inv(…), brackets [A, b; 0, 1].`;
      case 'shapes':
        return p.b ? `The sizes do not match: ${p.a} ${p.op} ${p.b}.` : `${p.op} needs a square matrix, not ${p.a}.`;
      case 'singular':
        return 'A division by zero or the inverse of a singular matrix.';
      case 'noInverse':
        return `Without inverting the ${p.size}×${p.size}: use Rᵀ (R' or R^T), the inverse of a rotation, and 1/s, as the statement asks.`;
      case 'divideByMatrix':
        return `A division by a ${p.shape} matrix: 1/s R' is read 1/(s R'), an implicit product binding tighter than /. Write (1/s)*R', or R'/s.`;
      case 'size':
        return `${p.name}(…) takes sizes from 1 to 4, as in eye(3) or zeros(3, 1).`;
      case 'blocks':
        return 'The blocks of the matrix do not fit together: each row of blocks must have the same height, each column the same width (0 stands for a zero block).';
      case 'rowLengths':
        return 'Every row of the matrix needs the same number of blocks: write 0 for a zero block, as in [R, t; 0, 1] (not 0 0 0 1: the 0 under R is its whole zero row).';
      case 'reassigned':
        return `“${p.name}” is given by the statement: name your intermediate value otherwise.`;
      case 'result':
        return `The expression gives a ${p.shape}, but a ${p.expected} matrix is asked.`;
    }
  },
  fr: (p) => {
    switch (p.key) {
      case 'syntax':
        return `L’expression est illisible vers le caractère ${p.char} : vérifiez les crochets, les virgules et les opérateurs.`;
      case 'unknownName':
        return `Nom inconnu « ${p.name} » : l’expression peut utiliser ${p.known}.`;
      case 'unknownFunction':
        return `Fonction inconnue « ${p.name} » : utilisez inv(…), transpose(…), ' ou ^T.`;
      case 'unsupported':
        return `« ${p.what} » ne fait pas partie de ces expressions : utilisez + − * /, ', ^T, ^-1, inv(…), les crochets [A, b; 0, 1].`;
      case 'shapes':
        return p.b
          ? `Les tailles ne correspondent pas : ${shapeFr(p.a)} ${p.op} ${shapeFr(p.b)}.`
          : `${p.op} demande une matrice carrée, pas ${shapeFr(p.a)}.`;
      case 'singular':
        return 'Une division par zéro, ou l’inverse d’une matrice singulière.';
      case 'noInverse':
        return `Sans inverser la ${p.size}×${p.size} : utilisez Rᵀ (R' ou R^T), l’inverse d’une rotation, et 1/s, comme le demande l’énoncé.`;
      case 'divideByMatrix':
        return `Une division par une matrice ${p.shape} : 1/s R' se lit 1/(s R'), le produit implicite étant prioritaire sur /. Écrivez (1/s)*R', ou R'/s.`;
      case 'size':
        return `${p.name}(…) prend des tailles de 1 à 4, comme dans eye(3) ou zeros(3, 1).`;
      case 'blocks':
        return 'Les blocs de la matrice ne s’assemblent pas : chaque ligne de blocs doit avoir la même hauteur, chaque colonne la même largeur (0 désigne un bloc nul).';
      case 'rowLengths':
        return 'Chaque ligne de la matrice doit avoir le même nombre de blocs : écrivez 0 pour un bloc nul, comme dans [R, t; 0, 1] (et non 0 0 0 1 : le 0 sous R est toute sa ligne nulle).';
      case 'reassigned':
        return `« ${p.name} » est donné par l’énoncé : nommez autrement votre valeur intermédiaire.`;
      case 'result':
        return `L’expression donne ${p.shape === 'number' ? 'un nombre' : `une matrice ${p.shape}`}, alors qu’une matrice ${p.expected} est demandée.`;
    }
  },
};

export type Evaluation =
  { readonly ok: true; readonly value: Matrix } | { readonly ok: false; readonly message: (lang: Lang) => string };

/** A number token followed by spaces and another number, inside brackets: MATLAB's entry separator. */
const SPACED_NUMBERS = /(?<![\w.])(\d+\.?\d*|\.\d+)\s+(?=\.?\d)/g;

/**
 * The text as mathjs reads it: the typeset signs a student copies from the page (− × · ᵀ ⁻¹ ’) as
 * ASCII, and inside brackets `0 0 0 1` as MATLAB reads it, four entries (mathjs would multiply them).
 */
export function normalizeExpression(text: string): string {
  const ascii = text
    .replace(/[−–]/g, '-')
    .replace(/[×·⋅∗]/g, '*')
    .replace(/ᵀ/g, "'")
    .replace(/⁻¹/g, '^-1')
    .replace(/[’′]/g, "'");
  let depth = 0,
    out = '',
    segment = '';
  const flush = () => {
    out += depth > 0 ? segment.replace(SPACED_NUMBERS, '$1, ') : segment;
    segment = '';
  };
  for (const c of ascii) {
    if (c === '[' || c === ']') {
      flush();
      depth = Math.max(0, depth + (c === '[' ? 1 : -1));
      out += c;
    } else segment += c;
  }
  flush();
  return out;
}

/** Parses once; evaluates at a scope of symbols; the result must be `rows × cols`. */
export function compileExpression(
  text: string,
  options: Options = {},
): (scope: ReadonlyMap<string, Value>, rows: number, cols: number) => Evaluation {
  let node: MathNode | null = null;
  let problem: Problem | null = null;
  try {
    node = parse(normalizeExpression(text.slice(0, 2000)));
  } catch (e) {
    // mathjs refuses rows of different lengths in a literal, as in [R, t; 0, 0, 0, 1]
    const rowLengths = e instanceof Error && /dimension/i.test(e.message);
    problem = rowLengths
      ? { key: 'rowLengths' }
      : { key: 'syntax', char: typeof (e as { char?: unknown }).char === 'number' ? (e as { char: number }).char : 0 };
  }
  return (scope, rows, cols) => {
    if (problem || !node) return failed(problem!);
    try {
      const value = evaluate(node, new Map(scope), options);
      if (typeof value === 'number' || value.rows !== rows || value.cols !== cols)
        return failed({ key: 'result', shape: shape(value), expected: `${rows}×${cols}` });
      if (!value.data.every(Number.isFinite)) return failed({ key: 'singular' });
      return { ok: true, value };
    } catch (e) {
      if (e instanceof ExpressionError) return failed(e.problem);
      return failed({ key: 'unsupported', what: '…' }); // e.g. a stack overflow on a huge nesting
    }
  };
}
const failed = (problem: Problem): Evaluation => ({ ok: false, message: (lang) => MESSAGES[lang](problem) });
