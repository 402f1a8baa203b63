/**
 * What the contract's texts share: the language switch, the instance's values read back from its
 * params, the engine's answer (the one `check` compares with), and the Euler conventions in words.
 */
import { DEG, euler, mat3, type EulerConvention, type Mat3, type Vec3 } from '../../../math';
import { DEFINITIONS } from '../../../exercises';
import { chunk } from '../../../exercises/catalog';
import type { Lang } from '../../../i18n';
import { tdeg } from './format';
import type { Params } from './types';

export const say = (lang: Lang, en: string, fr: string): string => (lang === 'fr' ? fr : en);

export const mat3Of = (p: Params, key: string): Mat3 => mat3.fromRows(chunk(p[key] as number[], 3));
export const vec3Of = (p: Params, key: string): Vec3 => p[key] as Vec3;
export const convOf = (p: Params): EulerConvention => p.conv as EulerConvention;

/** The right answer exactly as the checker has it (so a solution never disagrees with `check`). */
export function engineAnswer<T>(id: string, p: Params): T {
  const d = DEFINITIONS.find((x) => x.id === id);
  if (!d) throw new RangeError(`No exercise “${id}”.`);
  return d.answer(p as Record<string, unknown>) as T;
}

/**
 * The lecture's slide the exercise comes from, as its title is printed; `lectureNamed` when the sentence already says
 * "the lecture".
 */
export function slide(lang: Lang, title: string, lectureNamed = false): string {
  return lectureNamed
    ? say(lang, `(slide “${title}”)`, `(diapositive « ${title} »)`)
    : say(lang, `(lecture, slide “${title}”)`, `(cours, diapositive « ${title} »)`);
}

const AXIS = ['x', 'y', 'z'] as const;
export const ANGLE = ['\\alpha', '\\beta', '\\gamma'] as const;

export const axesOf = (conv: EulerConvention): [number, number, number] =>
  [...conv.toUpperCase()].map((l) => 'XYZ'.indexOf(l)) as [number, number, number];
export const isIntrinsic = (conv: EulerConvention): boolean => conv === conv.toUpperCase();
export const axisName = (k: number): string => AXIS[k]!;

/**
 * The written order of the factors: intrinsic `XYZ` is Rx(α) Ry(β) Rz(γ), extrinsic `xyz` is Rz(γ) Ry(β) Rx(α) (indices
 * into the angles).
 */
export const factorOrder = (conv: EulerConvention): [number, number, number] =>
  isIntrinsic(conv) ? [0, 1, 2] : [2, 1, 0];

/** `R = R_x(\alpha)\,R_y(\beta)\,R_z(\gamma)` for XYZ, the middle angle optionally given (a lock). */
export function convProduct(conv: EulerConvention, middle?: string, letter = 'R'): string {
  const axes = axesOf(conv);
  return factorOrder(conv)
    .map((i) => `${letter}_${axisName(axes[i]!)}(${i === 1 && middle !== undefined ? middle : ANGLE[i]})`)
    .join('\\,');
}

/** The convention in words: its name, intrinsic or extrinsic, R as a product, and about which axes each angle turns. */
export function convWords(conv: EulerConvention, lang: Lang): string {
  const [a, b, c] = axesOf(conv).map((k) => `$${axisName(k)}$`) as [string, string, string];
  const R = `$R = ${convProduct(conv)}$`;
  if (isIntrinsic(conv)) {
    return say(
      lang,
      `${conv} (intrinsic, moving axes: ${R}, that is $\\alpha$ about ${a}, then $\\beta$ about the new ${b} axis, then $\\gamma$ about the new ${c} axis)`,
      `${conv} (intrinsèque, axes mobiles : ${R}, soit $\\alpha$ autour de ${a}, puis $\\beta$ autour du nouvel axe ${b}, puis $\\gamma$ autour du nouvel axe ${c})`,
    );
  }
  return say(
    lang,
    `${conv} (extrinsic, fixed axes: ${R}, that is $\\alpha$ about ${a} first, then $\\beta$ about ${b}, then $\\gamma$ about ${c})`,
    `${conv} (extrinsèque, axes fixes : ${R}, soit d’abord $\\alpha$ autour de ${a}, puis $\\beta$ autour de ${b}, puis $\\gamma$ autour de ${c})`,
  );
}

/** The site's active R_x, and how it relates to the lecture's first Euler slide (which prints the transpose). */
export function activeNote(lang: Lang): string {
  const Rx =
    'R_x(\\alpha) = \\begin{pmatrix}1 & 0 & 0\\\\ 0 & \\cos\\alpha & -\\sin\\alpha\\\\ 0 & \\sin\\alpha & \\cos\\alpha\\end{pmatrix}';
  return say(
    lang,
    `The elementary rotations are the active ones, which turn the vector: $${Rx}$, and likewise $R_y$, $R_z$. The first slide on Euler angles prints $R_x$ and $R_z$ transposed (their passive form), hence their signs of $\\sin$ the other way round; its $R_y$, and the slide on gimbal lock, use the active form, as here.`,
    `Les rotations élémentaires sont les rotations actives, qui font tourner le vecteur : $${Rx}$, et de même $R_y$, $R_z$. La première diapositive sur les angles d’Euler imprime $R_x$ et $R_z$ transposées (leur forme passive), d’où leurs signes de $\\sin$ inversés ; son $R_y$, et la diapositive du gimbal lock, utilisent la forme active, comme ici.`,
  );
}

export const eulerDegOf = (R: Mat3, conv: EulerConvention): Vec3 =>
  euler.fromMat3(R, conv).map((x) => x / DEG) as unknown as Vec3;

/** Angles in degrees as a tuple, separated as `tt` separates numbers: (30°, −45°, 10°) / (30° ; −45° ; 10°). */
export const tdegTuple = (deg: readonly number[], lang: Lang): string =>
  `(${deg.map((x) => tdeg(x, lang)).join(lang === 'fr' ? ' ;\\ ' : ',\\ ')})`;

/** Between a function's numeric arguments: a comma, or in French a semicolon (the comma is the decimal mark there). */
export const argSep = (lang: Lang): string => (lang === 'fr' ? ' ;\\ ' : ', ');
