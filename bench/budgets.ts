/**
 * The pages' budgets (issue 24), defined once: `bench/pages.mjs` checks its figures against them and
 * README's bench section shows `budgetsTable()` verbatim (tests/unit/bench-budgets.test.ts keeps the two
 * equal). The math part's budget (ours ≤ 1.0× the faster peer returning a new value) is bench/math.ts's own
 * `--check`.
 */
export interface Budget {
  readonly id: 'bytes' | 'busy' | 'input' | 'drag' | 'picture4';
  /** The figure, as the tables name it. */
  readonly figure: string;
  readonly limit: number;
  /** What `limit` counts: an absolute unit, or a multiple of the bare three.js page's figure in the same run. */
  readonly unit: 'KB' | 'ms' | '× bare';
  /** Which measures it applies to. */
  readonly applies: string;
}

export const BUDGETS: readonly Budget[] = [
  {
    id: 'bytes',
    figure: 'JS+CSS gzip loaded without scrolling (KaTeX and plots included: they load after the first frame)',
    limit: 250,
    unit: 'KB',
    applies: 'every page',
  },
  {
    id: 'busy',
    figure: 'main-thread busy (CPU) until the first frame',
    limit: 1.5,
    unit: '× bare',
    applies: 'every page',
  },
  {
    id: 'input',
    figure: 'work per slider input (until the frame that draws it), p95',
    limit: 16,
    unit: 'ms',
    applies: 'every slider measure',
  },
  {
    id: 'drag',
    figure: 'dragging a 3D view (input → two frames), p95',
    limit: 1.15,
    unit: '× bare',
    applies: "every drag measure, against bare's orbit",
  },
  {
    id: 'picture4',
    figure: 'input → picture (two frames) at CPU ×4, p95',
    limit: 50,
    unit: 'ms',
    applies: 'every input measure',
  },
];

export type BudgetId = Budget['id'];

export function budget(id: BudgetId): Budget {
  const found = BUDGETS.find((b) => b.id === id);
  if (!found) throw new Error(`No budget "${id}"`);
  return found;
}

/** One figure of one measure against its budget. */
export interface Verdict {
  readonly budget: BudgetId;
  readonly subject: string;
  /** The figure in the budget's unit (a ratio for `× bare`). */
  readonly value: number;
  readonly ok: boolean;
}

/** What the check reads from a run: every field a figure of the same run (undefined: not measured). */
export interface RunFigures {
  readonly bare: { readonly busyMs?: number; readonly orbitP95Ms?: number };
  readonly pages: readonly { readonly name: string; readonly initialBytes?: number; readonly busyMs?: number }[];
  readonly inputs: readonly {
    readonly name: string;
    readonly kind: 'slider' | 'type' | 'drag';
    readonly p95Ms?: number;
    readonly p95MsAtX4?: number;
  }[];
}

/** Every budgeted figure of a run, judged; a figure not measured (or a ratio without its bare figure) is left out. */
export function checkBudgets(run: RunFigures): Verdict[] {
  const verdicts: Verdict[] = [];
  const judge = (id: BudgetId, subject: string, value: number | undefined) => {
    if (value === undefined || !Number.isFinite(value)) return;
    verdicts.push({ budget: id, subject, value, ok: value <= budget(id).limit });
  };
  const ratio = (x: number | undefined, of: number | undefined) =>
    x === undefined || of === undefined || of <= 0 ? undefined : x / of;
  for (const p of run.pages) {
    judge('bytes', p.name, p.initialBytes === undefined ? undefined : p.initialBytes / 1024);
    judge('busy', p.name, ratio(p.busyMs, run.bare.busyMs));
  }
  for (const m of run.inputs) {
    // a typed key is not aligned to frames as a drag's moves are: its one frame holds a wait for the next
    if (m.kind === 'drag') judge('drag', m.name, ratio(m.p95Ms, run.bare.orbitP95Ms));
    else if (m.kind === 'slider') judge('input', m.name, m.p95Ms);
    judge('picture4', m.name, m.p95MsAtX4);
  }
  return verdicts;
}

/** A figure with its budget's mark: `288.0 ✗`. */
export function marked(verdict: Verdict | undefined, digits = 1): string {
  if (!verdict) return '—';
  return `${verdict.value.toFixed(digits)} ${verdict.ok ? '✓' : '✗'}`;
}

/** The budgets as a Markdown table: README's bench section holds it verbatim. */
export function budgetsTable(): string {
  const limit = (b: Budget) => (b.unit === '× bare' ? `≤ ${b.limit.toFixed(2)}× bare` : `≤ ${b.limit} ${b.unit}`);
  return [
    '| figure | budget | applies to |',
    '|---|---:|---|',
    ...BUDGETS.map((b) => `| ${b.figure} | ${limit(b)} | ${b.applies} |`),
  ].join('\n');
}
