/**
 * The texts of the interpolation and transforms exercises beyond the contract's (engine:
 * src/exercises/more-transforms.ts, whose step-by-step computations the solutions show).
 */
import { DEG, euler, mat3, vec3, type Mat3, type Quat, type Vec2, type Vec3 } from '../../../math';
import { affine } from '../../../exercises/catalog';
import {
  arcballSteps,
  cameraFromView,
  matrixOf,
  orderProducts,
  shortestPath,
  transformedNormal,
} from '../../../exercises/more-transforms';
import type { Lang } from '../../../i18n';
import { urlNumbers } from '../../../ui/url';
import { tc, tdeg, tm, tmFlat, tn, tt } from './format';
import type { ExerciseText } from './types';

const say = (lang: Lang, en: string, fr: string) => (lang === 'fr' ? fr : en);
/** A factor of a written-out sum: a negative number in parentheses. */
const tp = (x: number, lang: Lang) => (tn(x, lang).startsWith('-') ? `(${tn(x, lang)})` : tn(x, lang));
const sumOfProducts = (a: readonly number[], b: readonly number[], lang: Lang) =>
  a.map((x, i) => `${tp(x, lang)} \\times ${tp(b[i]!, lang)}`).join(' + ');
const eulerXyzDeg = (R: Mat3) => euler.fromMat3(R, 'XYZ').map((x) => x / DEG);
const m3 = (m: Mat3, lang: Lang) => tm(mat3.toRows(m), lang);
/** A tuple of symbols, separated as tt separates numbers: (x, y, z) / (x ; y ; z). */
const ts = (items: readonly string[], lang: Lang) => `(${items.join(lang === 'fr' ? ' ;\\ ' : ',\\ ')})`;

/** A unit vector of small integer direction as it is typed: (1, 2, 2)/3 is written ⅓ (1, 2, 2). */
function texUnit(v: readonly number[], lang: Lang): string {
  for (let k = 1; k <= 12; k++) {
    const w = v.map((x) => x * k);
    if (w.every((x) => Math.abs(x - Math.round(x)) < 1e-9))
      return k === 1 ? tt(w.map(Math.round), lang) : `\\tfrac{1}{${k}}\\,${tt(w.map(Math.round), lang)}`;
  }
  return tt(v, lang);
}

const shortestPathAngle: ExerciseText = {
  title: { en: 'The angle between two orientations', fr: 'L’angle entre deux orientations' },
  statement: (p, lang) => {
    const q = `$q_1 = ${tt(p.q1 as number[], lang)}$ ${say(lang, 'and', 'et')} $q_2 = ${tt(p.q2 as number[], lang)}$`;
    return say(
      lang,
      `Two orientations are given by the unit quaternions ${q}, written $${ts(['x', 'y', 'z', 'w'], lang)}$. What is the angle of the rotation that takes the first to the second along the shortest path (the one SLERP follows once the lecture’s test “if dot(q1, q2) < 0, q2 = −q2” is applied)? Give it in degrees, between $0^\\circ$ and $180^\\circ$.`,
      `Deux orientations sont données par les quaternions unitaires ${q}, écrits $${ts(['x', 'y', 'z', 'w'], lang)}$. Quel est l’angle de la rotation qui fait passer de la première à la seconde par le chemin le plus court (celui que suit SLERP après le test du cours « si dot(q1, q2) < 0, q2 = −q2 ») ? Donnez-le en degrés, entre $0^\\circ$ et $180^\\circ$.`,
    );
  },
  hints: (_p, lang) => [
    say(
      lang,
      'The rotation taking $q_1$ to $q_2$ is $q_2 q_1^*$: its real part is the dot product $q_1 \\cdot q_2$.',
      'La rotation qui fait passer de $q_1$ à $q_2$ est $q_2 q_1^*$ : sa partie réelle est le produit scalaire $q_1 \\cdot q_2$.',
    ),
    say(
      lang,
      'A unit quaternion of real part $w$ turns by $2 \\arccos(w)$. But $q$ and $-q$ are the same rotation: which of the two goes the short way?',
      'Un quaternion unitaire de partie réelle $w$ fait tourner de $2 \\arccos(w)$. Mais $q$ et $-q$ sont la même rotation : lequel des deux prend le chemin court ?',
    ),
    say(
      lang,
      'When $q_1 \\cdot q_2 < 0$, take $-q_2$: the angle is $2 \\arccos |q_1 \\cdot q_2|$, between $0^\\circ$ and $180^\\circ$.',
      'Si $q_1 \\cdot q_2 < 0$, prenez $-q_2$ : l’angle vaut $2 \\arccos |q_1 \\cdot q_2|$, entre $0^\\circ$ et $180^\\circ$.',
    ),
  ],
  solution: (p, lang) => {
    const { dot, angleDeg, longDeg } = shortestPath(p);
    const sign =
      dot < 0
        ? say(
            lang,
            `It is negative: in the 4D space of quaternions $q_1$ and $q_2$ are more than $90^\\circ$ apart ($\\arccos(${tn(dot, lang)}) = ${tdeg(longDeg / 2, lang)}$), so the rotation from $q_1$ to $q_2$ taken as it is turns by twice that, $2 \\arccos(${tn(dot, lang)}) = ${tdeg(longDeg, lang)}$: more than a half turn, the long way round. The lecture takes $-q_2$, the same orientation, and $q_1 \\cdot (-q_2) = ${tn(-dot, lang)}$.`,
            `Il est négatif : dans l’espace 4D des quaternions, $q_1$ et $q_2$ sont à plus de $90^\\circ$ l’un de l’autre ($\\arccos(${tn(dot, lang)}) = ${tdeg(longDeg / 2, lang)}$), donc la rotation de $q_1$ à $q_2$ prise telle quelle fait tourner du double, $2 \\arccos(${tn(dot, lang)}) = ${tdeg(longDeg, lang)}$ : plus d’un demi-tour, c’est le grand tour. Le cours prend $-q_2$, la même orientation, et $q_1 \\cdot (-q_2) = ${tn(-dot, lang)}$.`,
          )
        : say(
            lang,
            'It is positive: $q_2$ is kept, the path from $q_1$ to $q_2$ is already the short one.',
            'Il est positif : on garde $q_2$, le chemin de $q_1$ à $q_2$ est déjà le plus court.',
          );
    return [
      `$$q_1 \\cdot q_2 = x_1 x_2 + y_1 y_2 + z_1 z_2 + w_1 w_2$$ $$= ${sumOfProducts(p.q1 as number[], p.q2 as number[], lang)} = ${tn(dot, lang)}$$`,
      sign,
      `$$\\theta = 2 \\arccos |q_1 \\cdot q_2| = 2 \\arccos(${tn(Math.abs(dot), lang)}) = ${tdeg(angleDeg, lang)}$$`,
    ];
  },
  concept: (p) => ({
    page: 'interpolation',
    query: {
      conv: 'XYZ',
      from: urlNumbers(euler.fromQuat(p.q1 as Quat, 'XYZ').map((x) => x / DEG)),
      to: urlNumbers(euler.fromQuat(p.q2 as Quat, 'XYZ').map((x) => x / DEG)),
      t: '0.5',
    },
  }),
};

const polarDecomposition: ExerciseText = {
  title: { en: 'Polar decomposition: the rotation part', fr: 'Décomposition polaire : la partie rotation' },
  statement: (p, lang) =>
    say(
      lang,
      `The linear part of a key transformation is $M = ${tmFlat(p.M as number[], lang)}$. Write it as $M = R D$, with $R$ a rotation and $D$ symmetric positive definite (the lecture’s polar decomposition), and give $R$, row by row.`,
      `La partie linéaire d’une transformation clé est $M = ${tmFlat(p.M as number[], lang)}$. Écrivez-la $M = R D$, avec $R$ une rotation et $D$ symétrique définie positive (la décomposition polaire du cours), et donnez $R$, ligne par ligne.`,
    ),
  hints: (_p, lang) => [
    say(
      lang,
      'The lecture gets $R$ from the SVD $M = W \\Sigma V^T$ as $R = W V^T$, or by the iteration $R_0 = M$, $R_{i+1} = \\frac{1}{2} (R_i + (R_i^{-1})^T)$.',
      'Le cours obtient $R$ par la SVD $M = W \\Sigma V^T$, avec $R = W V^T$, ou par l’itération $R_0 = M$, $R_{i+1} = \\frac{1}{2} (R_i + (R_i^{-1})^T)$.',
    ),
    say(
      lang,
      'By hand: $M^T M = D R^T R D = D^2$. Here $D$ has small integer entries: find the symmetric $D$ with $D^2 = M^T M$, then $R = M D^{-1}$.',
      'À la main : $M^T M = D R^T R D = D^2$. Ici $D$ a de petits coefficients entiers : cherchez la matrice symétrique $D$ telle que $D^2 = M^T M$, puis $R = M D^{-1}$.',
    ),
    say(
      lang,
      'Check your $R$: $R^T R = I$, $\\det R = 1$, and $R^T M$ (which is $D$) is symmetric.',
      'Vérifiez votre $R$ : $R^T R = I$, $\\det R = 1$, et $R^T M$ (qui vaut $D$) est symétrique.',
    ),
  ],
  solution: (p, lang) => {
    const M = matrixOf(p.M);
    const { R, D } = mat3.polar(M);
    const MtM = mat3.multiply(mat3.transpose(M), M);
    const eigen = [...mat3.svd(D).sigma]
      .sort((a, b) => a - b)
      .map((x) => tn(x, lang))
      .join(lang === 'fr' ? ' ;\\ ' : ',\\ ');
    return [
      say(
        lang,
        `$M = R D$ gives $M^T M = D R^T R D = D^2$: $$M^T M = ${m3(MtM, lang)}$$`,
        `$M = R D$ donne $M^T M = D R^T R D = D^2$ : $$M^T M = ${m3(MtM, lang)}$$`,
      ),
      say(
        lang,
        `Its symmetric positive definite square root (eigenvalues $${eigen}$, all positive; check $D^2 = M^T M$): $$D = ${m3(D, lang)}$$`,
        `Sa racine carrée symétrique définie positive (valeurs propres $${eigen}$, toutes positives ; vérifiez $D^2 = M^T M$) : $$D = ${m3(D, lang)}$$`,
      ),
      say(
        lang,
        `Then $R = M D^{-1}$, the rotation nearest to $M$ (the SVD gives the same $R = W V^T$), with $R^T R = I$ and $\\det R = ${tn(mat3.determinant(R), lang)}$: $$R = ${m3(R, lang)}$$`,
        `Alors $R = M D^{-1}$, la rotation la plus proche de $M$ (la SVD donne la même, $R = W V^T$), avec $R^T R = I$ et $\\det R = ${tn(mat3.determinant(R), lang)}$ : $$R = ${m3(R, lang)}$$`,
      ),
    ];
  },
  concept: (p) => ({ page: 'affine', query: { m1: urlNumbers(affine(matrixOf(p.M), [0, 0, 0])), polar: 'm1' } }),
};

const trVsRt: ExerciseText = {
  title: {
    en: 'TR or RT: the order of a rotation and a translation',
    fr: 'TR ou RT : l’ordre d’une rotation et d’une translation',
  },
  statement: (p, lang) => {
    const given = `$R = ${tmFlat(p.R as number[], lang)}$`,
      t = `$t = ${tc(p.t as number[], lang)}$`;
    const first = p.order === 'rotate-first';
    return say(
      lang,
      `Let ${given} be a rotation and ${t} a translation. Give the 4×4 matrix $M$ (row by row, for column vectors: $p' = M p$) of the transformation that ${first ? 'first rotates by $R$ (about the origin), then translates by $t$' : 'first translates by $t$, then rotates by $R$ (about the origin)'}.`,
      `Soit ${given} une rotation et ${t} une translation. Donnez la matrice 4×4 $M$ (ligne par ligne, pour des vecteurs colonnes : $p' = M p$) de la transformation qui applique ${first ? 'd’abord la rotation $R$ (autour de l’origine), puis la translation de vecteur $t$' : 'd’abord la translation de vecteur $t$, puis la rotation $R$ (autour de l’origine)'}.`,
    );
  },
  hints: (_p, lang) => [
    say(
      lang,
      'Matrices act on coordinates from right to left: the transformation applied first is the factor on the right.',
      'Les matrices s’appliquent aux coordonnées de droite à gauche : la transformation appliquée en premier est le facteur de droite.',
    ),
    say(
      lang,
      'Write $T = \\begin{pmatrix} I & t \\\\ 0 & 1 \\end{pmatrix}$ and $\\begin{pmatrix} R & 0 \\\\ 0 & 1 \\end{pmatrix}$ as 4×4 blocks, and multiply them block by block.',
      'Écrivez $T = \\begin{pmatrix} I & t \\\\ 0 & 1 \\end{pmatrix}$ et $\\begin{pmatrix} R & 0 \\\\ 0 & 1 \\end{pmatrix}$ comme matrices 4×4 par blocs, et multipliez-les bloc par bloc.',
    ),
    say(
      lang,
      '$T R$ and $R T$ have the same rotation block $R$; only their last column differs: $t$ for one, $R t$ for the other.',
      '$T R$ et $R T$ ont le même bloc de rotation $R$ ; seule leur dernière colonne diffère : $t$ pour l’un, $R t$ pour l’autre.',
    ),
  ],
  solution: (p, lang) => {
    const { TR, RT, Rt } = orderProducts(p);
    const t = p.t as Vec3;
    const R = tmFlat(p.R as number[], lang);
    if (p.order === 'rotate-first') {
      return [
        say(
          lang,
          'The rotation acts first, so it is the factor on the right: $M = T R$.',
          'La rotation agit d’abord : c’est le facteur de droite, $M = T R$.',
        ),
        `$$T R = \\begin{pmatrix} I & t \\\\ 0 & 1 \\end{pmatrix} \\begin{pmatrix} R & 0 \\\\ 0 & 1 \\end{pmatrix} = \\begin{pmatrix} R & t \\\\ 0 & 1 \\end{pmatrix}$$ ${say(lang, `The last column is $t = ${tt(t, lang)}$ itself: the object turns about the origin, then moves by $t$.`, `La dernière colonne est $t = ${tt(t, lang)}$ lui-même : l’objet tourne autour de l’origine, puis se déplace de $t$.`)} ${say(lang, `(The other order, $R T$, would put $R t = ${tt(Rt, lang)}$ there.)`, `(L’autre ordre, $R T$, y mettrait $R t = ${tt(Rt, lang)}$.)`)}`,
        `$$M = ${tmFlat(TR, lang)}$$`,
      ];
    }
    return [
      say(
        lang,
        'The translation acts first, so it is the factor on the right: $M = R T$.',
        'La translation agit d’abord : c’est le facteur de droite, $M = R T$.',
      ),
      `$$R T = \\begin{pmatrix} R & 0 \\\\ 0 & 1 \\end{pmatrix} \\begin{pmatrix} I & t \\\\ 0 & 1 \\end{pmatrix} = \\begin{pmatrix} R & R t \\\\ 0 & 1 \\end{pmatrix}$$ ${say(lang, 'The translation is turned too: the rotation still turns about the origin, after the object has moved.', 'La translation tourne elle aussi : la rotation se fait toujours autour de l’origine, après le déplacement de l’objet.')}`,
      `$$R t = ${R} ${tc(t, lang)} = ${tc(Rt, lang)}$$`,
      `$$M = ${tmFlat(RT, lang)}$$`,
    ];
  },
  concept: (p) => ({
    page: 'transforms',
    query: {
      mode: 'order',
      conv: 'XYZ',
      euler: urlNumbers(eulerXyzDeg(matrixOf(p.R))),
      trans: urlNumbers(p.t as number[]),
    },
  }),
};

const cameraPosition: ExerciseText = {
  title: { en: 'Where is the camera? Reading the View matrix', fr: 'Où est la caméra ? Lire la matrice View' },
  statement: (p, lang) => {
    const view = `$$\\text{View} = ${tmFlat(cameraFromView(p).view, lang)}$$`;
    return say(
      lang,
      `A camera’s View matrix (world coordinates → view coordinates, built as gluLookAt and camera.lookAt build it) is ${view} Where is the camera? Give its position $e$ (the eye) in world coordinates, $${ts(['x', 'y', 'z'], lang)}$.`,
      `La matrice View d’une caméra (coordonnées monde → coordonnées vue, construite comme le font gluLookAt et camera.lookAt) est ${view} Où se trouve la caméra ? Donnez sa position $e$ (eye) en coordonnées monde, $${ts(['x', 'y', 'z'], lang)}$.`,
    );
  },
  hints: (_p, lang) => [
    say(
      lang,
      '$\\text{View} = \\text{Cam}^{-1}$, and $\\text{Cam} = \\begin{pmatrix} O & e \\\\ 0 & 1 \\end{pmatrix}$ has the camera’s position $e$ in its last column.',
      '$\\text{View} = \\text{Cam}^{-1}$, et $\\text{Cam} = \\begin{pmatrix} O & e \\\\ 0 & 1 \\end{pmatrix}$ porte la position $e$ de la caméra dans sa dernière colonne.',
    ),
    say(
      lang,
      'So $\\text{View} = \\begin{pmatrix} O^T & -O^T e \\\\ 0 & 1 \\end{pmatrix}$: the upper-left block is $R^T$ with $R = O$ a rotation, whose inverse is its transpose.',
      'Donc $\\text{View} = \\begin{pmatrix} O^T & -O^T e \\\\ 0 & 1 \\end{pmatrix}$ : le bloc en haut à gauche est $R^T$, avec $R = O$ une rotation, dont l’inverse est la transposée.',
    ),
    say(
      lang,
      'With $t$ the last column, $t = -R^T e$: solve for $e$, multiplying by $R$ on the left.',
      'En notant $t$ la dernière colonne, $t = -R^T e$ : isolez $e$ en multipliant à gauche par $R$.',
    ),
  ],
  solution: (p, lang) => {
    const { R, t, Rt, eye } = cameraFromView(p);
    return [
      say(
        lang,
        `The blocks: $\\text{View} = \\begin{pmatrix} R^T & t \\\\ 0 & 1 \\end{pmatrix}$ with $t = ${tc(t, lang)}$, and $R$ the transpose of the 3×3 block (its columns are right, up and back): $$R = ${m3(R, lang)}$$`,
        `Les blocs : $\\text{View} = \\begin{pmatrix} R^T & t \\\\ 0 & 1 \\end{pmatrix}$ avec $t = ${tc(t, lang)}$, et $R$ la transposée du bloc 3×3 (ses colonnes sont right, up et back) : $$R = ${m3(R, lang)}$$`,
      ),
      say(
        lang,
        `From $t = -R^T e$ and $R R^T = I$: $e = -R t$, with $R t = ${tt(Rt, lang)}$.`,
        `De $t = -R^T e$ et $R R^T = I$ : $e = -R t$, avec $R t = ${tt(Rt, lang)}$.`,
      ),
      say(
        lang,
        `$$e = -R t = ${tt(eye, lang)}$$ Check: $\\text{View} \\, ${ts(['e', '1'], lang)} = ${tt([0, 0, 0, 1], lang)}$, the eye is the origin of view space.`,
        `$$e = -R t = ${tt(eye, lang)}$$ Vérification : $\\text{View} \\, ${ts(['e', '1'], lang)} = ${tt([0, 0, 0, 1], lang)}$, l’œil est l’origine de l’espace vue.`,
      ),
    ];
  },
  concept: (p) => ({
    page: 'camera',
    query: {
      mode: 'lookat',
      eye: urlNumbers(p.eye as number[]),
      target: urlNumbers(p.target as number[]),
      up: urlNumbers(p.up as number[]),
    },
  }),
};

const arcballRotation: ExerciseText = {
  title: { en: 'The ArcBall’s rotation for a drag', fr: 'ArcBall : la rotation d’un déplacement du curseur' },
  statement: (p, lang) => {
    const pts = `$p_1 = ${tt(p.p1 as number[], lang)}$ ${say(lang, 'to', 'à')} $p_2 = ${tt(p.p2 as number[], lang)}$`;
    return say(
      lang,
      `The cursor is dragged from ${pts}, in normalized screen units (the unit circle is the ball). Following the lecture’s ArcBall (ProjectionArcBall of each point, then the rotation between the two projected vectors), give the rotation as a unit quaternion $${ts(['x', 'y', 'z', 'w'], lang)}$.`,
      `Le curseur est déplacé de ${pts}, en unités d’écran normalisées (le cercle unité est la boule). En suivant l’ArcBall du cours (ProjectionArcBall de chaque point, puis la rotation entre les deux vecteurs projetés), donnez la rotation sous forme de quaternion unitaire $${ts(['x', 'y', 'z', 'w'], lang)}$.`,
    );
  },
  hints: (_p, lang) => [
    say(
      lang,
      `Project each point: its distance $d$ to the centre chooses the branch, the sphere $z = \\sqrt{1 - d^2}$ below $\\frac{1}{\\sqrt{2}} \\approx ${tn(Math.SQRT1_2, lang)}$, the hyperbola $z = \\frac{1}{2d}$ beyond.`,
      `Projetez chaque point : sa distance $d$ au centre choisit la branche, la sphère $z = \\sqrt{1 - d^2}$ en dessous de $\\frac{1}{\\sqrt{2}} \\approx ${tn(Math.SQRT1_2, lang)}$, l’hyperbole $z = \\frac{1}{2d}$ au-delà.`,
    ),
    say(
      lang,
      'A point on the hyperbola is not a unit vector: normalize both projections, to $u_1$ and $u_2$, before taking the rotation between them.',
      'Un point de l’hyperbole n’est pas un vecteur unitaire : normalisez les deux projections, en $u_1$ et $u_2$, avant de prendre la rotation entre elles.',
    ),
    say(
      lang,
      `The rotation between $u_1$ and $u_2$: $n = \\frac{u_1 \\times u_2}{\\| u_1 \\times u_2 \\|}$, $\\theta = \\arccos(u_1 \\cdot u_2)$, then $q = ${ts(['n \\sin\\frac{\\theta}{2}', '\\cos\\frac{\\theta}{2}'], lang)}$.`,
      `La rotation entre $u_1$ et $u_2$ : $n = \\frac{u_1 \\times u_2}{\\| u_1 \\times u_2 \\|}$, $\\theta = \\arccos(u_1 \\cdot u_2)$, puis $q = ${ts(['n \\sin\\frac{\\theta}{2}', '\\cos\\frac{\\theta}{2}'], lang)}$.`,
    ),
  ],
  solution: (p, lang) => {
    const s = arcballSteps(p.p1 as Vec2, p.p2 as Vec2);
    const projection = (i: 0 | 1) => {
      const sphere = s.d[i] < Math.SQRT1_2;
      const z = sphere ? `\\sqrt{1 - d_${i + 1}^2}` : `\\frac{1}{2 d_${i + 1}}`;
      const branch = sphere ? say(lang, 'the sphere', 'la sphère') : say(lang, 'the hyperbola', 'l’hyperbole');
      return say(
        lang,
        `$d_${i + 1} = \\| p_${i + 1} \\| = ${tn(s.d[i], lang)}$, ${sphere ? 'below' : 'beyond'} $\\frac{1}{\\sqrt{2}}$: ${branch}, $z = ${z}$, $$P_${i + 1} = ${tt(s.P[i], lang)}$$`,
        `$d_${i + 1} = \\| p_${i + 1} \\| = ${tn(s.d[i], lang)}$, ${sphere ? 'en dessous de' : 'au-delà de'} $\\frac{1}{\\sqrt{2}}$ : ${branch}, $z = ${z}$, $$P_${i + 1} = ${tt(s.P[i], lang)}$$`,
      );
    };
    return [
      projection(0),
      projection(1),
      say(lang, 'Normalized (a point of the sphere already is):', 'Normalisés (un point de la sphère l’est déjà) :') +
        ` $$u_1 = ${tt(s.u[0], lang)}$$ $$u_2 = ${tt(s.u[1], lang)}$$`,
      `$$u_1 \\cdot u_2 = ${tn(s.cos, lang)}, \\quad \\theta = \\arccos(u_1 \\cdot u_2) = ${tdeg(s.angleDeg, lang)}$$ $$n = \\frac{u_1 \\times u_2}{\\| u_1 \\times u_2 \\|} = ${tt(s.axis, lang)}$$`,
      `$$q = ${ts(['n \\sin\\tfrac{\\theta}{2}', '\\cos\\tfrac{\\theta}{2}'], lang)}$$ $$= ${tt(s.q, lang)}$$`,
    ];
  },
  concept: (p) => ({ page: 'arcball', query: { p1: urlNumbers(p.p1 as number[]), p2: urlNumbers(p.p2 as number[]) } }),
};

const transformNormal: ExerciseText = {
  title: { en: 'A normal after a model transform', fr: 'Transformer une normale' },
  statement: (p, lang) => {
    const n = `$n = ${texUnit(p.n as number[], lang)}$`,
      M = `$M = ${tmFlat(p.M as number[], lang)}$`;
    return say(
      lang,
      `At a point of a surface the unit normal is ${n}. The object is transformed by a model matrix of linear part ${M} (points: $p' = M p$). Give the unit normal $n'$ of the transformed surface at the image point, $${ts(['x', 'y', 'z'], lang)}$.`,
      `En un point d’une surface, la normale unitaire est ${n}. L’objet est transformé par une matrice Model de partie linéaire ${M} (les points : $p' = M p$). Donnez la normale unitaire $n'$ de la surface transformée au point image, $${ts(['x', 'y', 'z'], lang)}$.`,
    );
  },
  hints: (_p, lang) => [
    say(
      lang,
      "Tangent vectors follow $M$ ($t' = M t$), but the normal must stay orthogonal to them: $n' \\cdot t' = 0$.",
      "Les vecteurs tangents suivent $M$ ($t' = M t$), mais la normale doit leur rester orthogonale : $n' \\cdot t' = 0$.",
    ),
    say(
      lang,
      '$(N n) \\cdot (M t) = n^T (N^T M) t$ vanishes for every tangent $t$ when $N^T M = I$, that is $N = (M^{-1})^T$.',
      '$(N n) \\cdot (M t) = n^T (N^T M) t$ s’annule pour tout vecteur tangent $t$ si $N^T M = I$, c’est-à-dire $N = (M^{-1})^T$.',
    ),
    say(
      lang,
      '$N n$ is not a unit vector in general: divide it by its norm. (The length of $n$ does not matter, so you may compute with its integer direction.)',
      '$N n$ n’est pas unitaire en général : divisez-le par sa norme. (La longueur de $n$ n’intervient pas : vous pouvez calculer avec sa direction entière.)',
    ),
  ],
  solution: (p, lang) => {
    const M = matrixOf(p.M);
    const det = mat3.determinant(M);
    const { N, Nn, n } = transformedNormal(p);
    const cofactors = mat3.toRows(N).map((r) => r.map((x) => Math.round(x * det)));
    return [
      say(
        lang,
        `$\\det M = ${tn(det, lang)}$, and $(M^{-1})^T$ is the cofactor matrix over the determinant: $$N = (M^{-1})^T = \\frac{1}{${tn(det, lang)}} ${tm(cofactors, lang)}$$`,
        `$\\det M = ${tn(det, lang)}$, et $(M^{-1})^T$ est la matrice des cofacteurs divisée par le déterminant : $$N = (M^{-1})^T = \\frac{1}{${tn(det, lang)}} ${tm(cofactors, lang)}$$`,
      ),
      `$$N n = \\frac{1}{${tn(det, lang)}} ${tm(cofactors, lang)} ${tc(p.n as number[], lang)} = ${tc(Nn, lang)}$$`,
      say(
        lang,
        `$\\| N n \\| = ${tn(vec3.length(Nn), lang)}$, so $$n' = \\frac{N n}{\\| N n \\|} = ${tt(n, lang)}$$`,
        `$\\| N n \\| = ${tn(vec3.length(Nn), lang)}$, donc $$n' = \\frac{N n}{\\| N n \\|} = ${tt(n, lang)}$$`,
      ),
    ];
  },
  concept: (p) => ({ page: 'normals', query: { m: urlNumbers(p.M as number[]) } }),
};

export const MORE_TRANSFORMS_TEXTS: Readonly<Record<string, ExerciseText>> = {
  'shortest-path-angle': shortestPathAngle,
  'polar-decomposition': polarDecomposition,
  'tr-vs-rt': trVsRt,
  'camera-position': cameraPosition,
  'arcball-rotation': arcballRotation,
  'transform-normal': transformNormal,
};
