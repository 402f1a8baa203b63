/**
 * The lecture's three affine exercises answered as expressions (src/exercises/symbolic.ts): what may
 * be typed, the derivation by blocks, and the transforms page at one random instance of the symbols.
 */
import { euler, mat3, type Vec3 } from '../../../math';
import { exampleInstance } from '../../../exercises';
import { urlNumbers } from '../../../ui/url';
import type { Lang } from '../../../i18n';
import type { ConceptLink, ExerciseText, Params } from './types';

const by = (lang: Lang, en: string, fr: string) => (lang === 'fr' ? fr : en);

/** How an expression is typed: said once per statement. */
const SYNTAX = {
  en: "Type it as an expression: blocks as “[A, b; 0, 1]” (a 0 stands for the zero block its place needs), products with “*” (or a space), “I” the 3×3 identity (as in T(v) = [I, v; 0, 1]), the transpose as “R'” or “R^T”, the inverse as “inv(M)” or “M^-1”; you may name an intermediate value first: “c = …; [R, …; 0, 1]”. It is checked by evaluating it at several random instances of the symbols.",
  fr: "Tapez-la comme une expression : les blocs sous la forme « [A, b; 0, 1] » (un 0 désigne le bloc nul de la taille voulue), les produits avec « * » (ou une espace), « I » pour l’identité 3×3 (comme dans T(v) = [I, v; 0, 1]), la transposée « R' » ou « R^T », l’inverse « inv(M) » ou « M^-1 » ; vous pouvez d’abord nommer une valeur intermédiaire : « c = …; [R, …; 0, 1] ». Elle est vérifiée en l’évaluant pour plusieurs valeurs des symboles tirées au hasard.",
};
const SLIDE = {
  en: 'the lecture’s exercise (“Exercices sur les Transformations Affines”)',
  fr: 'l’exercice du cours (« Exercices sur les Transformations Affines »)',
};

const T = (v: string) => `\\begin{pmatrix} I & ${v} \\\\ 0 & 1 \\end{pmatrix}`;
const block = (a: string, b: string) => `\\begin{pmatrix} ${a} & ${b} \\\\ 0 & 1 \\end{pmatrix}`;

/** The transforms page at the instance the check evaluates first, R given by its XYZ angles. */
function transformsAt(
  id: string,
  mode: string,
  extra: (p: Params) => Record<string, string>,
): (params: Params) => ConceptLink {
  return () => {
    const p = exampleInstance(id, 1)!;
    const angles = euler
      .fromMat3(mat3.fromRows([0, 1, 2].map((i) => (p.R as number[]).slice(3 * i, 3 * i + 3))), 'XYZ')
      .map((x) => Math.round(((x * 180) / Math.PI) * 1e4) / 1e4);
    return { page: 'transforms', query: { mode, conv: 'XYZ', euler: urlNumbers(angles), ...extra(p) } };
  };
}

export const SYMBOLIC_TEXTS: Readonly<Record<string, ExerciseText>> = {
  'rotate-about-point-expr': {
    title: { en: 'Rotate about a point, as a formula', fr: 'Rotation autour d’un point, en formule' },
    statement: (_p, lang) =>
      by(
        lang,
        `From ${SLIDE.en}: give the 4×4 matrix that rotates by $R$ (3×3) about the point $p_0$ (a column) instead of about the origin, as an expression in R and p0 (and I). ${SYNTAX.en}`,
        `D’après ${SLIDE.fr} : donnez la matrice 4×4 qui fait tourner de $R$ (3×3) autour du point $p_0$ (une colonne) au lieu de l’origine, comme une expression en R et p0 (et I). ${SYNTAX.fr}`,
      ),
    hints: (_p, lang) => [
      by(
        lang,
        'Bring $p_0$ to the origin, rotate, bring it back: three matrices, the first applied on the right.',
        'Ramenez $p_0$ à l’origine, tournez, puis remettez-le en place : trois matrices, la première appliquée à droite.',
      ),
      by(
        lang,
        `$M = T(p_0)\\, R\\, T(-p_0)$ with $T(v) = ${T('v')}$: multiply the blocks.`,
        `$M = T(p_0)\\, R\\, T(-p_0)$ avec $T(v) = ${T('v')}$ : multipliez les blocs.`,
      ),
      by(
        lang,
        'The linear part stays $R$; the translation is what $R$ makes of $-p_0$, plus $p_0$.',
        'La partie linéaire reste $R$ ; la translation est ce que $R$ fait de $-p_0$, plus $p_0$.',
      ),
    ],
    solution: (_p, lang) => [
      by(
        lang,
        `Translate $p_0$ to the origin, rotate, translate back: $M = T(p_0)\\,${block('R', '0')}\\,T(-p_0)$.`,
        `On ramène $p_0$ à l’origine, on tourne, on le remet : $M = T(p_0)\\,${block('R', '0')}\\,T(-p_0)$.`,
      ),
      `$${block('R', '0')}${T('-p_0')} = ${block('R', '-R\\,p_0')}$`,
      `$${T('p_0')}${block('R', '-R\\,p_0')} = ${block('R', 'p_0 - R\\,p_0')}$`,
      by(
        lang,
        'Check: $M p_0 = R p_0 + p_0 - R p_0 = p_0$, the pivot stays put. Typed: “[R, p0 - R*p0; 0, 1]” (or “[R, -(R*p0) + p0; 0, 1]”, the same).',
        'Vérification : $M p_0 = R p_0 + p_0 - R p_0 = p_0$, le pivot ne bouge pas. À taper : « [R, p0 - R*p0; 0, 1] » (ou « [R, -(R*p0) + p0; 0, 1] », c’est la même).',
      ),
    ],
    concept: transformsAt('rotate-about-point-expr', 'pivot', (p) => ({ p0: urlNumbers(p.p0 as Vec3) })),
  },
  'rotate-about-barycenter-expr': {
    title: { en: 'Rotate about the barycenter, as a formula', fr: 'Rotation autour du barycentre, en formule' },
    statement: (_p, lang) =>
      by(
        lang,
        `From ${SLIDE.en}: an object is the triangle of the points $p_1, p_2, p_3$ (columns; $N = 3$). Give the 4×4 matrix that rotates it by $R$ about its barycenter, as an expression in R, p1, p2, p3 and N (and I). ${SYNTAX.en}`,
        `D’après ${SLIDE.fr} : un objet est le triangle des points $p_1, p_2, p_3$ (des colonnes ; $N = 3$). Donnez la matrice 4×4 qui le fait tourner de $R$ autour de son barycentre, comme une expression en R, p1, p2, p3 et N (et I). ${SYNTAX.fr}`,
      ),
    hints: (_p, lang) => [
      by(
        lang,
        'First the barycenter: $\\bar p = \\frac{1}{N}\\sum_i p_i$.',
        'D’abord le barycentre : $\\bar p = \\frac{1}{N}\\sum_i p_i$.',
      ),
      by(
        lang,
        'Then it is a rotation about a point, the point being $\\bar p$: $T(\\bar p)\\,R\\,T(-\\bar p)$.',
        'Ensuite, c’est une rotation autour d’un point, ce point étant $\\bar p$ : $T(\\bar p)\\,R\\,T(-\\bar p)$.',
      ),
      by(
        lang,
        'Name it first if you like: “c = …; [R, …; 0, 1]”.',
        'Nommez-le d’abord si vous voulez : « c = …; [R, …; 0, 1] ».',
      ),
    ],
    solution: (_p, lang) => [
      `$\\bar p = \\frac{1}{N}(p_1 + p_2 + p_3)$`,
      by(
        lang,
        `As for a pivot: $M = T(\\bar p)\\,${block('R', '0')}\\,T(-\\bar p) = ${block('R', '\\bar p - R\\,\\bar p')}$.`,
        `Comme pour un pivot : $M = T(\\bar p)\\,${block('R', '0')}\\,T(-\\bar p) = ${block('R', '\\bar p - R\\,\\bar p')}$.`,
      ),
      by(
        lang,
        'Typed: “c = (p1 + p2 + p3)/N; [R, c - R*c; 0, 1]”, or in one line “[R, (p1 + p2 + p3)/N - R*(p1 + p2 + p3)/N; 0, 1]”. On a mesh the mean of the vertices depends on how it is tessellated: it is not the centroid of the volume.',
        'À taper : « c = (p1 + p2 + p3)/N; [R, c - R*c; 0, 1] », ou sur une ligne « [R, (p1 + p2 + p3)/N - R*(p1 + p2 + p3)/N; 0, 1] ». Sur un maillage, la moyenne des sommets dépend du maillage : ce n’est pas le centre de gravité du volume.',
      ),
    ],
    concept: transformsAt('rotate-about-barycenter-expr', 'barycenter', () => ({})),
  },
  'inverse-srt-expr': {
    title: { en: 'The inverse of M = [sR t; 0 1], as a formula', fr: 'L’inverse de M = [sR t; 0 1], en formule' },
    statement: (_p, lang) =>
      by(
        lang,
        `From ${SLIDE.en}: $M = ${block('sR', 't')}$ with $s \\neq 0$ a uniform scale, $R$ a rotation and $t$ a translation (a column). Give $M^{-1}$ as an expression in s, R and t (and I), without inverting the 4×4 (no inv(…) or ^-1 of it; R' is allowed). ${SYNTAX.en}`,
        `D’après ${SLIDE.fr} : $M = ${block('sR', 't')}$ avec $s \\neq 0$ un facteur d’échelle uniforme, $R$ une rotation et $t$ une translation (une colonne). Donnez $M^{-1}$ comme une expression en s, R et t (et I), sans inverser la 4×4 (ni inv(…) ni ^-1 de celle-ci ; R' est permis). ${SYNTAX.fr}`,
      ),
    hints: (_p, lang) => [
      by(
        lang,
        '$M = T(t)\\,(sR)$: undo the factors in the reverse order.',
        '$M = T(t)\\,(sR)$ : défaites les facteurs dans l’ordre inverse.',
      ),
      by(
        lang,
        '$(sR)^{-1} = \\frac{1}{s} R^T$, since $R^T R = I$; and $T(t)^{-1} = T(-t)$.',
        '$(sR)^{-1} = \\frac{1}{s} R^T$, puisque $R^T R = I$ ; et $T(t)^{-1} = T(-t)$.',
      ),
      by(
        lang,
        'In $M^{-1} = (sR)^{-1}\\,T(-t)$, the linear part acts on $-t$ too.',
        'Dans $M^{-1} = (sR)^{-1}\\,T(-t)$, la partie linéaire agit aussi sur $-t$.',
      ),
    ],
    solution: (_p, lang) => [
      `$M = ${T('t')}${block('sR', '0')} \\;\\Rightarrow\\; M^{-1} = ${block('sR', '0')}^{-1}${T('t')}^{-1}$`,
      `$= ${block('\\frac{1}{s}R^T', '0')}${T('-t')} = ${block('\\frac{1}{s}R^T', '-\\frac{1}{s}R^T t')}$`,
      by(
        lang,
        "Check: $M^{-1}M$ has linear part $\\frac{1}{s}R^T sR = I$ and translation $\\frac{1}{s}R^T t - \\frac{1}{s}R^T t = 0$. Typed: “[(1/s)*R', -(1/s)*R'*t; 0, 1]”. The classic slip is to put just −t as the translation.",
        "Vérification : $M^{-1}M$ a pour partie linéaire $\\frac{1}{s}R^T sR = I$ et pour translation $\\frac{1}{s}R^T t - \\frac{1}{s}R^T t = 0$. À taper : « [(1/s)*R', -(1/s)*R'*t; 0, 1] ». Mettre seulement −t en translation est l’erreur classique.",
      ),
    ],
    concept: transformsAt('inverse-srt-expr', 'inverse', (p) => ({
      s: urlNumbers([p.s as number]),
      trans: urlNumbers(p.t as Vec3),
    })),
  },
};
