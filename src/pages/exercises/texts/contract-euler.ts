/**
 * The contract's exercises on Euler angles: to a quaternion, from a matrix, and where the gimbal
 * locks. Conventions are scipy's strings (src/math/euler.ts), said in words in every statement.
 */
import { DEG, mat3, quat, type EulerConvention, type Mat3, type Quat, type Vec3 } from '../../../math';
import { isProper } from '../../../exercises/catalog';
import type { Lang } from '../../../i18n';
import { urlNumbers } from '../../../ui/url';
import {
  activeNote,
  ANGLE,
  axesOf,
  axisName,
  convOf,
  convProduct,
  convWords,
  tdegTuple,
  engineAnswer,
  factorOrder,
  isIntrinsic,
  mat3Of,
  say,
  slide,
  argSep,
} from './contract-common';
import { tdeg, tmFlat, tn, tt } from './format';
import type { ExerciseText } from './types';

const EULER_SLIDE = 'Rotation: Focus angles d’Euler';
const anglesTex = (deg: readonly number[], lang: Lang) =>
  deg.map((x, i) => `${ANGLE[i]} = ${tdeg(x, lang)}`).join(',\\ ');

/** The quaternion of a turn about one coordinate axis: (sin(φ/2) e_k, cos(φ/2)). */
function axisQuat(k: number, rad: number): Quat {
  const q = [0, 0, 0, Math.cos(rad / 2)];
  q[k] = Math.sin(rad / 2);
  return q as unknown as Quat;
}

const eulerToQuat: ExerciseText = {
  title: { en: 'Euler angles to a quaternion', fr: 'Des angles d’Euler au quaternion' },
  statement: (p, lang) =>
    say(
      lang,
      `A rotation is given by its Euler angles ${slide(lang, EULER_SLIDE)} in the convention ${convWords(convOf(p), lang)}: $$${anglesTex(p.anglesDeg as Vec3, lang)}.$$ Give its unit quaternion $q = (x, y, z, w)$, vector part first, as the lecture writes it.`,
      `Une rotation est donnée par ses angles d’Euler ${slide(lang, EULER_SLIDE)} dans la convention ${convWords(convOf(p), lang)} : $$${anglesTex(p.anglesDeg as Vec3, lang)}.$$ Donnez son quaternion unitaire $q = (x ;\\ y ;\\ z ;\\ w)$, partie vectorielle d’abord, comme l’écrit le cours.`,
    ),
  hints: (p, lang) => [
    say(
      lang,
      'Each factor of the product is a turn about one coordinate axis, whose quaternion is immediate; the product of quaternions composes rotations just as the product of matrices does.',
      'Chaque facteur du produit est une rotation autour d’un axe de coordonnées, dont le quaternion est immédiat ; le produit de quaternions compose les rotations comme le produit de matrices.',
    ),
    say(
      lang,
      `$q_x(\\alpha) = (\\sin\\frac{\\alpha}{2}, 0, 0, \\cos\\frac{\\alpha}{2})$, and likewise about $y$ and $z$; then $q = ${convProduct(convOf(p), undefined, 'q')}$, in the same order as $R$.`,
      `$q_x(\\alpha) = (\\sin\\frac{\\alpha}{2} ;\\ 0 ;\\ 0 ;\\ \\cos\\frac{\\alpha}{2})$, et de même autour de $y$ et $z$ ; puis $q = ${convProduct(convOf(p), undefined, 'q')}$, dans le même ordre que $R$.`,
    ),
    say(
      lang,
      'Here: halve the three angles, write the three quaternions, then multiply them from left to right with the lecture’s product formula.',
      'Ici : divisez les trois angles par deux, écrivez les trois quaternions, puis multipliez-les de gauche à droite avec la formule du produit du cours.',
    ),
  ],
  solution: (p, lang) => {
    const conv = convOf(p),
      deg = p.anglesDeg as Vec3,
      axes = axesOf(conv),
      order = factorOrder(conv);
    const name = (i: number) => `q_${axisName(axes[i]!)}(${ANGLE[i]})`;
    const E = deg.map((x, i) => axisQuat(axes[i]!, x * DEG));
    const partial = quat.multiply(E[order[0]]!, E[order[1]]!);
    const factors = `$$\\begin{gathered}${[0, 1, 2].map((i) => `${name(i)} = ${tt(E[i]!, lang)}`).join(' \\\\ ')}\\end{gathered}$$`;
    return [
      say(
        lang,
        `The half angles: $$${deg.map((x, i) => `\\tfrac{${ANGLE[i]}}{2} = ${tdeg(x / 2, lang)}`).join(',\\ ')}.$$`,
        `Les demi-angles : $$${deg.map((x, i) => `\\tfrac{${ANGLE[i]}}{2} = ${tdeg(x / 2, lang)}`).join(',\\ ')}.$$`,
      ),
      say(
        lang,
        `The three factors of $q = ${convProduct(conv, undefined, 'q')}$: ${factors}`,
        `Les trois facteurs de $q = ${convProduct(conv, undefined, 'q')}$ : ${factors}`,
      ),
      say(
        lang,
        `The first two: $$${name(order[0])}\\,${name(order[1])} = ${tt(partial, lang)}.$$`,
        `Les deux premiers : $$${name(order[0])}\\,${name(order[1])} = ${tt(partial, lang)}.$$`,
      ),
      say(
        lang,
        `Times the third: $$q = ${tt(engineAnswer<number[]>('euler-to-quat', p), lang)}.$$ ($-q$ is the same rotation and is just as right.)`,
        `Multiplié par le troisième : $$q = ${tt(engineAnswer<number[]>('euler-to-quat', p), lang)}.$$ ($-q$ représente la même rotation : c’est tout aussi juste.)`,
      ),
    ];
  },
  concept: (p) => ({ page: 'representations', query: { conv: convOf(p), euler: urlNumbers(p.anglesDeg as Vec3) } }),
};

/**
 * The five entries of a Tait-Bryan R that give its angles, as R[row][col] = sign × (expression):
 * sin β alone, then sin α cos β and cos α cos β, then sin γ cos β and cos γ cos β (checked for all
 * 12 conventions in tests/unit/exercise-texts-contract.test.ts).
 */
interface Entry {
  readonly row: number;
  readonly col: number;
  readonly sign: 1 | -1;
}
export function taitBryanEntries(conv: EulerConvention): { sb: Entry; sa: Entry; ca: Entry; sc: Entry; cc: Entry } {
  const [i, j, k] = axesOf(conv);
  const e = (((i - j) * (j - k) * (k - i)) / 2 === 1 ? 1 : -1) as 1 | -1; // +1 for xyz, yzx, zxy
  const m = (sign: number) => (sign > 0 ? 1 : -1) as 1 | -1;
  return isIntrinsic(conv)
    ? {
        sb: { row: i, col: k, sign: e },
        sa: { row: j, col: k, sign: m(-e) },
        ca: { row: k, col: k, sign: 1 },
        sc: { row: i, col: j, sign: m(-e) },
        cc: { row: i, col: i, sign: 1 },
      }
    : {
        sb: { row: k, col: i, sign: m(-e) },
        sa: { row: k, col: j, sign: e },
        ca: { row: k, col: k, sign: 1 },
        sc: { row: j, col: i, sign: e },
        cc: { row: i, col: i, sign: 1 },
      };
}

const entryName = (x: Entry) => `R_{${axisName(x.row)}${axisName(x.col)}}`;
const signed = (x: Entry, tex: string) => (x.sign > 0 ? tex : `-${tex}`);
const valueOf = (R: Mat3, x: Entry) => x.sign * mat3.toRows(R)[x.row]![x.col]!;

const matrixToEuler: ExerciseText = {
  title: { en: 'Euler angles of a matrix', fr: 'Angles d’Euler d’une matrice' },
  statement: (p, lang) =>
    say(
      lang,
      `Take the rotation $$R = ${tmFlat(p.R as number[], lang)}.$$ Give its Euler angles $(\\alpha, \\beta, \\gamma)$ in degrees ${slide(lang, EULER_SLIDE)}, in the convention ${convWords(convOf(p), lang)}; with $\\beta$ in $[-90^\\circ, 90^\\circ]$.`,
      `Soit la rotation $$R = ${tmFlat(p.R as number[], lang)}.$$ Donnez ses angles d’Euler $(\\alpha ;\\ \\beta ;\\ \\gamma)$ en degrés ${slide(lang, EULER_SLIDE)}, dans la convention ${convWords(convOf(p), lang)} ; avec $\\beta$ dans $[-90^\\circ, 90^\\circ]$.`,
    ),
  hints: (p, lang) => {
    const x = taitBryanEntries(convOf(p));
    return [
      say(
        lang,
        `Multiply out $R = ${convProduct(convOf(p))}$ and look for an entry that is $\\pm\\sin\\beta$ alone.`,
        `Développez $R = ${convProduct(convOf(p))}$ et cherchez un coefficient égal à $\\pm\\sin\\beta$ tout seul.`,
      ),
      say(
        lang,
        `Here $${entryName(x.sb)} = ${signed(x.sb, '\\sin\\beta')}$; the rest of its row and its column hold $\\cos\\beta$ times $\\sin$ and $\\cos$ of $\\alpha$ and of $\\gamma$, which $\\operatorname{atan2}$ turns into angles.`,
        `Ici $${entryName(x.sb)} = ${signed(x.sb, '\\sin\\beta')}$ ; le reste de sa ligne et de sa colonne contient $\\cos\\beta$ fois les $\\sin$ et $\\cos$ de $\\alpha$ et de $\\gamma$, que $\\operatorname{atan2}$ change en angles.`,
      ),
      say(
        lang,
        'With $\\beta$ in $[-90^\\circ, 90^\\circ]$, $\\cos\\beta > 0$ here: it leaves the signs alone, so $\\alpha$ and $\\gamma$ are each one $\\operatorname{atan2}$ of two entries.',
        'Avec $\\beta$ dans $[-90^\\circ, 90^\\circ]$, on a ici $\\cos\\beta > 0$ : il ne change pas les signes, donc $\\alpha$ et $\\gamma$ sont chacun l’$\\operatorname{atan2}$ de deux coefficients.',
      ),
    ];
  },
  solution: (p, lang) => {
    const conv = convOf(p),
      R = mat3Of(p, 'R'),
      x = taitBryanEntries(conv);
    const e = (y: Entry) => tn(mat3.toRows(R)[y.row]![y.col]!, lang);
    const atan2 = (s: Entry, c: Entry) =>
      `\\operatorname{atan2}(${signed(s, entryName(s))}${argSep(lang)}${entryName(c)}) = \\operatorname{atan2}(${tn(valueOf(R, s), lang)}${argSep(lang)}${tn(valueOf(R, c), lang)}) = ${tdeg(Math.atan2(valueOf(R, s), valueOf(R, c)) / DEG, lang)}`;
    const answer = engineAnswer<number[]>('matrix-to-euler', p);
    const entries = `\\begin{gathered}${entryName(x.sb)} = ${signed(x.sb, '\\sin\\beta')} \\\\ ${entryName(x.sa)} = ${signed(x.sa, '\\sin\\alpha\\cos\\beta')},\\ ${entryName(x.ca)} = \\cos\\alpha\\cos\\beta \\\\ ${entryName(x.sc)} = ${signed(x.sc, '\\sin\\gamma\\cos\\beta')},\\ ${entryName(x.cc)} = \\cos\\gamma\\cos\\beta\\end{gathered}`;
    return [
      activeNote(lang),
      say(
        lang,
        `Multiplying out $R = ${convProduct(conv)}$ gives, among others, $$${entries}$$`,
        `En développant $R = ${convProduct(conv)}$, on trouve entre autres $$${entries}$$`,
      ),
      say(
        lang,
        `$\\beta = \\arcsin(${signed(x.sb, entryName(x.sb))}) = \\arcsin(${tn(valueOf(R, x.sb), lang)}) = ${tdeg(Math.asin(valueOf(R, x.sb)) / DEG, lang)}$ (here $${entryName(x.sb)} = ${e(x.sb)}$), so $\\cos\\beta > 0$.`,
        `$\\beta = \\arcsin(${signed(x.sb, entryName(x.sb))}) = \\arcsin(${tn(valueOf(R, x.sb), lang)}) = ${tdeg(Math.asin(valueOf(R, x.sb)) / DEG, lang)}$ (ici $${entryName(x.sb)} = ${e(x.sb)}$), donc $\\cos\\beta > 0$.`,
      ),
      say(
        lang,
        `$$\\begin{gathered}\\alpha = ${atan2(x.sa, x.ca)} \\\\ \\gamma = ${atan2(x.sc, x.cc)}\\end{gathered}$$`,
        `$$\\begin{gathered}\\alpha = ${atan2(x.sa, x.ca)} \\\\ \\gamma = ${atan2(x.sc, x.cc)}\\end{gathered}$$`,
      ),
      say(
        lang,
        `So $$(\\alpha, \\beta, \\gamma) = ${tdegTuple(answer, lang)}.$$ The other triple of the same rotation, $(\\alpha \\pm 180^\\circ, 180^\\circ - \\beta, \\gamma \\pm 180^\\circ)$, is accepted too, but its $\\beta$ is outside $[-90^\\circ, 90^\\circ]$.`,
        `D’où $$(\\alpha ;\\ \\beta ;\\ \\gamma) = ${tdegTuple(answer, lang)}.$$ L’autre triplet de la même rotation, $(\\alpha \\pm 180^\\circ ;\\ 180^\\circ - \\beta ;\\ \\gamma \\pm 180^\\circ)$, est accepté aussi, mais son $\\beta$ sort de $[-90^\\circ, 90^\\circ]$.`,
      ),
    ];
  },
  concept: (p) => ({
    page: 'euler',
    query: { conv: convOf(p), euler: urlNumbers(engineAnswer<number[]>('matrix-to-euler', p)) },
  }),
};

/** At the lock β, R depends on α + γ or on α − γ only: which one (found by turning α one way and γ the other). */
function lockedCombination(conv: EulerConvention, betaDeg: number): '+' | '-' {
  const R = (a: number, c: number) => mat3.fromEuler([a * DEG, betaDeg * DEG, c * DEG], conv);
  const same = (m: Mat3, n: Mat3) => [...m].every((x, i) => Math.abs(x - n[i]!) < 1e-12);
  return same(R(30, 10), R(40, 0)) ? '+' : '-';
}

const gimbalLock: ExerciseText = {
  title: { en: 'Where the gimbal locks', fr: 'Où survient le gimbal lock' },
  statement: (p, lang) =>
    say(
      lang,
      `Euler angles in the convention ${convWords(convOf(p), lang)}. For which value of the middle angle $\\beta$ does this convention lose a degree of freedom? This is the gimbal lock ${slide(lang, 'Limitations des angles d’Euler')}. Give one value, in degrees.`,
      `Angles d’Euler dans la convention ${convWords(convOf(p), lang)}. Pour quelle valeur de l’angle du milieu $\\beta$ cette convention perd-elle un degré de liberté ? C’est le gimbal lock, ou blocage de cardan ${slide(lang, 'Limitations des angles d’Euler')}. Donnez une valeur, en degrés.`,
    ),
  hints: (p, lang) => [
    say(
      lang,
      'The lock comes when the middle rotation lines up the axes of the first and third rotations: both angles then turn about the same axis.',
      'Le blocage survient quand la rotation du milieu aligne les axes de la première et de la troisième rotation : les deux angles tournent alors autour du même axe.',
    ),
    isProper(convOf(p))
      ? say(
          lang,
          'Here the first and third letters are the same axis (a proper Euler convention): they stay lined up when the middle rotation does nothing, or turns by half a turn.',
          'Ici la première et la troisième lettre désignent le même axe (convention d’Euler propre) : ils restent alignés si la rotation du milieu ne fait rien, ou fait un demi-tour.',
        )
      : say(
          lang,
          'Here the three axes are different (Tait-Bryan): the middle rotation must bring the third axis onto the first, which takes a quarter turn.',
          'Ici les trois axes sont différents (Tait-Bryan) : la rotation du milieu doit amener le troisième axe sur le premier, ce qui demande un quart de tour.',
        ),
    say(
      lang,
      `The lecture’s example, in XYZ: $R_x(\\alpha)\\,R_y(\\pi/2)\\,R_z(\\gamma)$ depends only on $\\alpha + \\gamma$. Find the $\\beta$ that does the same to $${convProduct(convOf(p))}$.`,
      `L’exemple du cours, en XYZ : $R_x(\\alpha)\\,R_y(\\pi/2)\\,R_z(\\gamma)$ ne dépend que de $\\alpha + \\gamma$. Cherchez le $\\beta$ qui fait de même pour $${convProduct(convOf(p))}$.`,
    ),
  ],
  solution: (p, lang) => {
    const conv = convOf(p),
      lock = engineAnswer<number>('gimbal-lock', p),
      other = isProper(conv) ? 180 : -90;
    const dep = (beta: number) => `\\alpha ${lockedCombination(conv, beta)} \\gamma`;
    return [
      say(
        lang,
        'The lock: the middle rotation lines up the first and third rotation axes, so $\\alpha$ and $\\gamma$ turn about one axis and only their sum or difference counts: two angles, one degree of freedom. With three different axes (Tait-Bryan) this happens at $\\beta = \\pm 90^\\circ$; with the first axis repeated last (proper Euler), at $\\beta = 0^\\circ$ or $180^\\circ$.',
        'Le blocage : la rotation du milieu aligne les axes de la première et de la troisième rotation, donc $\\alpha$ et $\\gamma$ tournent autour d’un même axe et seule leur somme ou leur différence compte : deux angles, un seul degré de liberté. Avec trois axes différents (Tait-Bryan), cela arrive pour $\\beta = \\pm 90^\\circ$ ; avec le premier axe répété en dernier (Euler propre), pour $\\beta = 0^\\circ$ ou $180^\\circ$.',
      ),
      say(
        lang,
        `Here, in ${conv}: at $\\beta = ${tdeg(lock, lang)}$, $R = ${convProduct(conv, tdeg(lock, lang))}$ depends only on $${dep(lock)}$; at $\\beta = ${tdeg(other, lang)}$, only on $${dep(other)}$.`,
        `Ici, en ${conv} : pour $\\beta = ${tdeg(lock, lang)}$, $R = ${convProduct(conv, tdeg(lock, lang))}$ ne dépend que de $${dep(lock)}$ ; pour $\\beta = ${tdeg(other, lang)}$, que de $${dep(other)}$.`,
      ),
      say(
        lang,
        `So $\\beta = ${tdeg(lock, lang)}$; $${tdeg(other, lang)}$ is just as right, and so is any angle a whole turn away from either.`,
        `D’où $\\beta = ${tdeg(lock, lang)}$ ; $${tdeg(other, lang)}$ est tout aussi juste, de même que tout angle qui en diffère d’un nombre entier de tours.`,
      ),
    ];
  },
  concept: (p) => ({
    page: 'euler',
    query: { conv: convOf(p), euler: urlNumbers([30, engineAnswer<number>('gimbal-lock', p), 20]) },
  }),
};

export const EULER_TEXTS: Readonly<Record<string, ExerciseText>> = {
  'euler-to-quat': eulerToQuat,
  'matrix-to-euler': matrixToEuler,
  'gimbal-lock': gimbalLock,
};
