/**
 * The contract's exercises on 4×4 transforms: the lecture's three ("Exercices sur les Transformations
 * Affines"), the view matrix and the normal matrix. Numbers from the instance, answers from the engine.
 */
import { mat3, vec3, type Mat3, type Vec3 } from '../../../math';
import { mean } from '../../../exercises/catalog';
import type { Lang } from '../../../i18n';
import { urlNumbers } from '../../../ui/url';
import { engineAnswer, eulerDegOf, mat3Of, say, slide, vec3Of } from './contract-common';
import { tc, tmFlat, tn, tt } from './format';
import type { ExerciseText, Params } from './types';

const AFFINE_SLIDE = 'Exercices sur les Transformations Affines';
const ROWS_4 = (lang: Lang) =>
  say(
    lang,
    'row by row (16 numbers, the last row $0\\ 0\\ 0\\ 1$)',
    'ligne par ligne (16 nombres, la dernière ligne étant $0\\ 0\\ 0\\ 1$)',
  );
const BLOCK = (A: string, t: string) => `\\begin{pmatrix} ${A} & ${t} \\\\ 0 & 1 \\end{pmatrix}`;

/** The transforms page at R (as XYZ angles) and a pivot: it shows T(p₀) R T(−p₀) step by step. */
function pivotLink(R: Mat3, p0: Vec3) {
  return {
    page: 'transforms',
    query: { mode: 'pivot', conv: 'XYZ', euler: urlNumbers(eulerDegOf(R, 'XYZ')), p0: urlNumbers(p0) },
  };
}

/** The steps shared by both pivots: R p, p − R p, then M. */
function pivotSteps(id: string, p: Params, R: Mat3, c: Vec3, name: string, lang: Lang): string[] {
  const Rc = mat3.transformVector(R, c);
  return [
    say(
      lang,
      `Turning about $${name}$ is: bring $${name}$ to the origin, turn, bring it back, $M = T(${name})\\,R\\,T(-${name})$ (applied right to left). In blocks, $$M = ${BLOCK('R', `${name} - R\\,${name}`)}.$$`,
      `Tourner autour de $${name}$, c’est ramener $${name}$ à l’origine, tourner, puis le remettre en place : $M = T(${name})\\,R\\,T(-${name})$ (appliquées de droite à gauche). Par blocs, $$M = ${BLOCK('R', `${name} - R\\,${name}`)}.$$`,
    ),
    say(
      lang,
      `First $R\\,${name}$: $$R\\,${name} = ${tc(Rc, lang)}.$$`,
      `D’abord $R\\,${name}$ : $$R\\,${name} = ${tc(Rc, lang)}.$$`,
    ),
    say(
      lang,
      `Then the translation part: $$${name} - R\\,${name} = ${tc(vec3.sub(c, Rc), lang)}.$$`,
      `Puis la partie translation : $$${name} - R\\,${name} = ${tc(vec3.sub(c, Rc), lang)}.$$`,
    ),
    say(
      lang,
      `So, row by row: $$M = ${tmFlat(engineAnswer<number[]>(id, p), lang)}.$$`,
      `D’où, ligne par ligne : $$M = ${tmFlat(engineAnswer<number[]>(id, p), lang)}.$$`,
    ),
  ];
}

const rotateAboutPoint: ExerciseText = {
  title: { en: 'Rotate about a point', fr: 'Rotation autour d’un point' },
  statement: (p, lang) =>
    say(
      lang,
      `The lecture’s first exercise ${slide(lang, AFFINE_SLIDE, true)}: express, as a $4\\times 4$ block matrix, the affine transform that applies the rotation $R$ about the point $p_0$. Here $$R = ${tmFlat(p.R as number[], lang)}, \\quad p_0 = ${tc(vec3Of(p, 'p0'), lang)}.$$ Give $M$ ${ROWS_4(lang)}.`,
      `Premier exercice du cours ${slide(lang, AFFINE_SLIDE, true)} : exprimez, sous forme de matrice bloc $4\\times 4$, la transformation affine qui applique la rotation $R$ autour du point $p_0$. Ici $$R = ${tmFlat(p.R as number[], lang)}, \\quad p_0 = ${tc(vec3Of(p, 'p0'), lang)}.$$ Donnez $M$ ${ROWS_4(lang)}.`,
    ),
  hints: (p, lang) => [
    say(
      lang,
      'A rotation matrix always turns about the origin. Bring $p_0$ to the origin first, and put it back afterwards.',
      'Une matrice de rotation tourne toujours autour de l’origine. Ramenez d’abord $p_0$ à l’origine, puis remettez-le en place.',
    ),
    say(
      lang,
      `$M = T(p_0)\\,R\\,T(-p_0)$, applied right to left; multiply the blocks: $M = ${BLOCK('R', 't')}$ with $t = p_0 - R\\,p_0$.`,
      `$M = T(p_0)\\,R\\,T(-p_0)$, appliquées de droite à gauche ; en multipliant les blocs, $M = ${BLOCK('R', 't')}$ avec $t = p_0 - R\\,p_0$.`,
    ),
    say(
      lang,
      `Here: compute $R\\,p_0$ with $p_0 = ${tt(vec3Of(p, 'p0'), lang)}$, subtract it from $p_0$, and write the result in the last column next to $R$.`,
      `Ici : calculez $R\\,p_0$ avec $p_0 = ${tt(vec3Of(p, 'p0'), lang)}$, retranchez-le de $p_0$, et écrivez le résultat dans la dernière colonne, à côté de $R$.`,
    ),
  ],
  solution: (p, lang) => pivotSteps('rotate-about-point', p, mat3Of(p, 'R'), vec3Of(p, 'p0'), 'p_0', lang),
  concept: (p) => pivotLink(mat3Of(p, 'R'), vec3Of(p, 'p0')),
};

/** The vertices, two to a line (a card is ≈ 460 px wide). */
const pointsTex = (points: readonly Vec3[], lang: Lang) =>
  `\\begin{gathered}${points.map((q, i) => `p_{${i + 1}} = ${tt(q, lang)}${i % 2 === 0 && i < points.length - 1 ? ',\\quad ' : i < points.length - 1 ? ' \\\\ ' : ''}`).join('')}\\end{gathered}`;

const rotateAboutBarycenter: ExerciseText = {
  title: { en: 'Rotate a shape about its barycenter', fr: 'Rotation d’une forme autour de son barycentre' },
  statement: (p, lang) => {
    const points = p.points as Vec3[],
      R = tmFlat(p.R as number[], lang),
      N = points.length;
    return say(
      lang,
      `The lecture’s second exercise ${slide(lang, AFFINE_SLIDE, true)}: a shape is a triangle mesh with vertices $(p_i)_{i \\in [1, N]}$; express the affine transform that turns it by $R$ about its barycenter. Here $N = ${N}$, $$${pointsTex(points, lang)}$$ and $$R = ${R}.$$ Give $M$ ${ROWS_4(lang)}.`,
      `Deuxième exercice du cours ${slide(lang, AFFINE_SLIDE, true)} : une forme est un maillage triangulaire de sommets $(p_i)_{i \\in [1, N]}$ ; exprimez la transformation affine qui la fait tourner de $R$ autour de son barycentre. Ici $N = ${N}$, $$${pointsTex(points, lang)}$$ et $$R = ${R}.$$ Donnez $M$ ${ROWS_4(lang)}.`,
    );
  },
  hints: (_p, lang) => [
    say(
      lang,
      'This is the rotation about a point, the point being the barycenter of the vertices.',
      'C’est la rotation autour d’un point, ce point étant le barycentre des sommets.',
    ),
    say(
      lang,
      `The barycenter is $c = \\frac{1}{N}\\sum_i p_i$; then $M = T(c)\\,R\\,T(-c) = ${BLOCK('R', 'c - R\\,c')}$.`,
      `Le barycentre est $c = \\frac{1}{N}\\sum_i p_i$ ; alors $M = T(c)\\,R\\,T(-c) = ${BLOCK('R', 'c - R\\,c')}$.`,
    ),
    say(
      lang,
      'Here: add up the vertices, divide by their number, then compute $R\\,c$ and $c - R\\,c$.',
      'Ici : additionnez les sommets, divisez par leur nombre, puis calculez $R\\,c$ et $c - R\\,c$.',
    ),
  ],
  solution: (p, lang) => {
    const points = p.points as Vec3[],
      c = mean(points);
    const sum = points.reduce((s, q) => vec3.add(s, q), [0, 0, 0] as Vec3);
    return [
      say(
        lang,
        `The barycenter: $$\\sum_i p_i = ${tt(sum, lang)}, \\quad c = \\frac{1}{${points.length}} \\sum_i p_i = ${tt(c, lang)}.$$`,
        `Le barycentre : $$\\sum_i p_i = ${tt(sum, lang)}, \\quad c = \\frac{1}{${points.length}} \\sum_i p_i = ${tt(c, lang)}.$$`,
      ),
      ...pivotSteps('rotate-about-barycenter', p, mat3Of(p, 'R'), c, 'c', lang),
    ];
  },
  concept: (p) => pivotLink(mat3Of(p, 'R'), mean(p.points as Vec3[])),
};

const inverseSrt: ExerciseText = {
  title: { en: 'Inverse of a transform (s, R, t)', fr: 'Inverse d’une transformation (s, R, t)' },
  statement: (p, lang) => {
    const values = `$$s = ${tn(p.s as number, lang)}, \\quad R = ${tmFlat(p.R as number[], lang)}, \\quad t = ${tc(vec3Of(p, 't'), lang)}.$$`;
    return say(
      lang,
      `The lecture’s third exercise ${slide(lang, AFFINE_SLIDE, true)}: $M$ is the affine transform of scale factor $s$, rotation $R$ and translation $t$, $M = ${BLOCK('sR', 't')}$. Express $M^{-1}$ in terms of $s$, $R$ and $t$, then compute it for ${values} Give $M^{-1}$ ${ROWS_4(lang)}.`,
      `Troisième exercice du cours ${slide(lang, AFFINE_SLIDE, true)} : $M$ est la transformation affine de facteur d’échelle $s$, de rotation $R$ et de translation $t$, $M = ${BLOCK('sR', 't')}$. Exprimez $M^{-1}$ en fonction de $s$, $R$ et $t$, puis calculez-la pour ${values} Donnez $M^{-1}$ ${ROWS_4(lang)}.`,
    );
  },
  hints: (_p, lang) => [
    say(
      lang,
      `$M$ applies $x \\mapsto sR\\,x + t$: undo the translation first, then the scaled rotation.`,
      `$M$ applique $x \\mapsto sR\\,x + t$ : on défait d’abord la translation, puis la rotation mise à l’échelle.`,
    ),
    say(
      lang,
      `For a block matrix, $${BLOCK('A', 't')}^{-1} = ${BLOCK('A^{-1}', '-A^{-1}t')}$; and $R^{-1} = R^T$ for a rotation, so $(sR)^{-1} = \\frac{1}{s}R^T$.`,
      `Pour une matrice bloc, $${BLOCK('A', 't')}^{-1} = ${BLOCK('A^{-1}', '-A^{-1}t')}$ ; et $R^{-1} = R^T$ pour une rotation, donc $(sR)^{-1} = \\frac{1}{s}R^T$.`,
    ),
    say(
      lang,
      'Here: transpose $R$, divide it by $s$, then compute $-\\frac{1}{s}R^T t$ for the last column.',
      'Ici : transposez $R$, divisez-la par $s$, puis calculez $-\\frac{1}{s}R^T t$ pour la dernière colonne.',
    ),
  ],
  solution: (p, lang) => {
    const s = p.s as number,
      R = mat3Of(p, 'R'),
      t = vec3Of(p, 't'),
      Rt = mat3.transpose(R);
    const A = [...Rt].map((x) => x / s),
      RtT = mat3.transformVector(Rt, t);
    return [
      say(
        lang,
        `In general: $$M^{-1} = ${BLOCK('\\frac{1}{s}R^T', '-\\frac{1}{s}R^T t')}$$ (check: $sR \\cdot \\frac{1}{s}R^T = I$ and $sR\\,(-\\frac{1}{s}R^T t) + t = 0$).`,
        `En général : $$M^{-1} = ${BLOCK('\\frac{1}{s}R^T', '-\\frac{1}{s}R^T t')}$$ (vérification : $sR \\cdot \\frac{1}{s}R^T = I$ et $sR\\,(-\\frac{1}{s}R^T t) + t = 0$).`,
      ),
      say(
        lang,
        `The linear part: $\\frac{1}{s} = ${tn(1 / s, lang)}$ and $$R^T = ${tmFlat(Rt, lang)}, \\quad \\tfrac{1}{s}R^T = ${tmFlat(A, lang)}.$$`,
        `La partie linéaire : $\\frac{1}{s} = ${tn(1 / s, lang)}$ et $$R^T = ${tmFlat(Rt, lang)}, \\quad \\tfrac{1}{s}R^T = ${tmFlat(A, lang)}.$$`,
      ),
      say(
        lang,
        `The translation: $$R^T t = ${tc(RtT, lang)}, \\quad -\\tfrac{1}{s}R^T t = ${tc(vec3.scale(RtT, -1 / s), lang)}.$$`,
        `La translation : $$R^T t = ${tc(RtT, lang)}, \\quad -\\tfrac{1}{s}R^T t = ${tc(vec3.scale(RtT, -1 / s), lang)}.$$`,
      ),
      say(
        lang,
        `So, row by row: $$M^{-1} = ${tmFlat(engineAnswer<number[]>('inverse-srt', p), lang)}.$$`,
        `D’où, ligne par ligne : $$M^{-1} = ${tmFlat(engineAnswer<number[]>('inverse-srt', p), lang)}.$$`,
      ),
    ];
  },
  concept: (p) => ({
    page: 'transforms',
    query: {
      mode: 'inverse',
      conv: 'XYZ',
      euler: urlNumbers(eulerDegOf(mat3Of(p, 'R'), 'XYZ')),
      trans: urlNumbers(vec3Of(p, 't')),
      s: urlNumbers([p.s as number]),
    },
  }),
};

const viewMatrix: ExerciseText = {
  title: { en: 'The view matrix', fr: 'La matrice View' },
  statement: (p, lang) => {
    const values = `$$\\begin{gathered}\\mathit{eye} = ${tt(vec3Of(p, 'eye'), lang)}, \\quad \\mathit{target} = ${tt(vec3Of(p, 'target'), lang)} \\\\ \\mathit{up} = ${tt(vec3Of(p, 'up'), lang)}\\end{gathered}$$`;
    return say(
      lang,
      `A camera sits at $\\mathit{eye}$ and looks at $\\mathit{target}$, with $\\mathit{up}$ as its rough vertical ${slide(lang, 'View matrix - Rappel')}: ${values} It looks along $-\\mathit{back}$, with $\\mathit{back} = (\\mathit{eye} - \\mathit{target}) / \\|\\mathit{eye} - \\mathit{target}\\|$, as gluLookAt, three.js and gl-matrix do. Give the matrix View (world coordinates → view coordinates) ${ROWS_4(lang)}.`,
      `Une caméra est placée en $\\mathit{eye}$ et regarde $\\mathit{target}$, avec $\\mathit{up}$ comme verticale approximative ${slide(lang, 'View matrix - Rappel')} : ${values} Elle regarde selon $-\\mathit{back}$, avec $\\mathit{back} = (\\mathit{eye} - \\mathit{target}) / \\|\\mathit{eye} - \\mathit{target}\\|$, comme gluLookAt, three.js et gl-matrix. Donnez la matrice View (coordonnées monde → coordonnées vue) ${ROWS_4(lang)}.`,
    );
  },
  hints: (_p, lang) => [
    say(
      lang,
      'View is the inverse of Cam, the matrix whose columns are the camera’s axes right, up, back and its position eye.',
      'View est l’inverse de Cam, la matrice dont les colonnes sont les axes de la caméra right, up, back et sa position eye.',
    ),
    say(
      lang,
      `$\\mathit{back} = \\frac{\\mathit{eye} - \\mathit{target}}{\\|\\mathit{eye} - \\mathit{target}\\|}$, $\\mathit{right} = \\frac{\\mathit{up} \\times \\mathit{back}}{\\|\\mathit{up} \\times \\mathit{back}\\|}$, $\\mathit{up}' = \\mathit{back} \\times \\mathit{right}$; with $O = (\\mathit{right}\\ \\mathit{up}'\\ \\mathit{back})$, $\\mathrm{View} = ${BLOCK('O^T', '-O^T \\mathit{eye}')}$.`,
      `$\\mathit{back} = \\frac{\\mathit{eye} - \\mathit{target}}{\\|\\mathit{eye} - \\mathit{target}\\|}$, $\\mathit{right} = \\frac{\\mathit{up} \\times \\mathit{back}}{\\|\\mathit{up} \\times \\mathit{back}\\|}$, $\\mathit{up}' = \\mathit{back} \\times \\mathit{right}$ ; avec $O = (\\mathit{right}\\ \\mathit{up}'\\ \\mathit{back})$, $\\mathrm{View} = ${BLOCK('O^T', '-O^T \\mathit{eye}')}$.`,
    ),
    say(
      lang,
      'Here: the rows of View are right, up′, back, each followed by minus its dot product with eye.',
      'Ici : les lignes de View sont right, up′, back, chacune suivie de l’opposé de son produit scalaire avec eye.',
    ),
  ],
  solution: (p, lang) => {
    const eye = vec3Of(p, 'eye'),
      target = vec3Of(p, 'target'),
      up = vec3Of(p, 'up');
    const d = vec3.sub(eye, target),
      back = vec3.normalize(d),
      c = vec3.cross(up, back),
      right = vec3.normalize(c),
      up2 = vec3.cross(back, right);
    const View = engineAnswer<number[]>('view-matrix', p); // camera.lookAt(eye, target, up)
    return [
      say(
        lang,
        `$\\mathit{eye} - \\mathit{target} = ${tt(d, lang)}$, of length $${tn(vec3.length(d), lang)}$, so $\\mathit{back} = ${tt(back, lang)}$.`,
        `$\\mathit{eye} - \\mathit{target} = ${tt(d, lang)}$, de norme $${tn(vec3.length(d), lang)}$, donc $\\mathit{back} = ${tt(back, lang)}$.`,
      ),
      say(
        lang,
        `$\\mathit{up} \\times \\mathit{back} = ${tt(c, lang)}$, of length $${tn(vec3.length(c), lang)}$, so $\\mathit{right} = ${tt(right, lang)}$; then $\\mathit{up}' = \\mathit{back} \\times \\mathit{right} = ${tt(up2, lang)}$.`,
        `$\\mathit{up} \\times \\mathit{back} = ${tt(c, lang)}$, de norme $${tn(vec3.length(c), lang)}$, donc $\\mathit{right} = ${tt(right, lang)}$ ; puis $\\mathit{up}' = \\mathit{back} \\times \\mathit{right} = ${tt(up2, lang)}$.`,
      ),
      say(
        lang,
        `The last column, $-O^T\\mathit{eye}$: $$\\begin{gathered}-\\mathit{right}\\cdot\\mathit{eye} = ${tn(-vec3.dot(right, eye), lang)} \\\\ -\\mathit{up}'\\cdot\\mathit{eye} = ${tn(-vec3.dot(up2, eye), lang)} \\\\ -\\mathit{back}\\cdot\\mathit{eye} = ${tn(-vec3.dot(back, eye), lang)}\\end{gathered}$$`,
        `La dernière colonne, $-O^T\\mathit{eye}$ : $$\\begin{gathered}-\\mathit{right}\\cdot\\mathit{eye} = ${tn(-vec3.dot(right, eye), lang)} \\\\ -\\mathit{up}'\\cdot\\mathit{eye} = ${tn(-vec3.dot(up2, eye), lang)} \\\\ -\\mathit{back}\\cdot\\mathit{eye} = ${tn(-vec3.dot(back, eye), lang)}\\end{gathered}$$`,
      ),
      say(
        lang,
        `So, row by row: $$\\mathrm{View} = ${tmFlat(View, lang)}.$$`,
        `D’où, ligne par ligne : $$\\mathrm{View} = ${tmFlat(View, lang)}.$$`,
      ),
    ];
  },
  concept: (p) => ({
    page: 'camera',
    query: {
      mode: 'lookat',
      eye: urlNumbers(vec3Of(p, 'eye')),
      target: urlNumbers(vec3Of(p, 'target')),
      up: urlNumbers(vec3Of(p, 'up')),
    },
  }),
};

const normalMatrix: ExerciseText = {
  title: { en: 'Transforming normals', fr: 'Transformation des normales' },
  statement: (p, lang) =>
    say(
      lang,
      `An object is transformed by a model matrix whose linear part is $$M = ${tmFlat(p.M as number[], lang)}.$$ Give the matrix $N$ that transforms its normals, $n' = N\\,n$ ${slide(lang, 'Normal Transform')}, row by row (9 numbers).`,
      `Un objet est transformé par une matrice Model dont la partie linéaire est $$M = ${tmFlat(p.M as number[], lang)}.$$ Donnez la matrice $N$ qui transforme ses normales, $n' = N\\,n$ ${slide(lang, 'Normal Transform')}, ligne par ligne (9 nombres).`,
    ),
  hints: (_p, lang) => [
    say(
      lang,
      "A normal must stay perpendicular to every tangent $t$, which $M$ carries to $t' = M\\,t$. $M$ itself does not do that here: it is not a rotation times a scale.",
      "Une normale doit rester orthogonale à toute tangente $t$, que $M$ envoie sur $t' = M\\,t$. $M$ elle-même ne le fait pas ici : ce n’est pas une rotation multipliée par une échelle.",
    ),
    say(
      lang,
      `$(N n)\\cdot(M t) = n^T (N^T M)\\, t = 0$ for every $t \\perp n$ as soon as $N^T M = I$, that is $N = (M^{-1})^T$.`,
      `$(N n)\\cdot(M t) = n^T (N^T M)\\, t = 0$ pour tout vecteur tangent $t \\perp n$ dès que $N^T M = I$, c’est-à-dire $N = (M^{-1})^T$.`,
    ),
    say(
      lang,
      'Here: compute $\\det M$, then $M^{-1}$ (cofactors over the determinant), then transpose it.',
      'Ici : calculez $\\det M$, puis $M^{-1}$ (les cofacteurs divisés par le déterminant), puis transposez.',
    ),
  ],
  solution: (p, lang) => {
    const M = mat3Of(p, 'M'),
      det = mat3.determinant(M);
    return [
      say(
        lang,
        `$\\det M = ${tn(det, lang)}$ (not zero: $M$ is invertible).`,
        `$\\det M = ${tn(det, lang)}$ (non nul : $M$ est inversible).`,
      ),
      say(lang, `$$M^{-1} = ${tmFlat(mat3.invert(M), lang)}.$$`, `$$M^{-1} = ${tmFlat(mat3.invert(M), lang)}.$$`),
      say(
        lang,
        `Transposed, row by row: $$N = (M^{-1})^T = ${tmFlat(engineAnswer<number[]>('normal-matrix', p), lang)}.$$ (Any non-zero multiple of $N$, such as the cofactor matrix, gives the same directions once the normals are normalized again; the exercise asks for $(M^{-1})^T$ itself.)`,
        `Transposée, ligne par ligne : $$N = (M^{-1})^T = ${tmFlat(engineAnswer<number[]>('normal-matrix', p), lang)}.$$ (Tout multiple non nul de $N$, comme la matrice des cofacteurs, donne les mêmes directions une fois les normales renormalisées ; l’exercice demande $(M^{-1})^T$ elle-même.)`,
      ),
    ];
  },
  concept: (p) => ({ page: 'normals', query: { m: urlNumbers(p.M as number[]) } }),
};

export const TRANSFORM_TEXTS: Readonly<Record<string, ExerciseText>> = {
  'rotate-about-point': rotateAboutPoint,
  'rotate-about-barycenter': rotateAboutBarycenter,
  'inverse-srt': inverseSrt,
  'view-matrix': viewMatrix,
  'normal-matrix': normalMatrix,
};
