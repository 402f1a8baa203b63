/**
 * The contract's exercises on axis-angle and quaternions (the product, Rodrigues, the rotation
 * between two vectors, SLERP) and the ArcBall's projection, in the lecture's notation: q = (x, y, z, w)
 * = (s, w) = (n sin(θ/2), cos(θ/2)).
 */
import { DEG, mat3, quat, vec3, type Quat, type Vec3 } from '../../../math';
import type { AxisAngleAnswer } from '../../../exercises';
import type { Lang } from '../../../i18n';
import { urlNumbers } from '../../../ui/url';
import { argSep, engineAnswer, eulerDegOf, say, slide, vec3Of } from './contract-common';
import { tdeg, tn, tt } from './format';
import type { ExerciseText, Params } from './types';

const QUAT_SLIDE = 'Rotation: Focus sur Quaternions';
const XYZW = (lang: Lang) =>
  say(
    lang,
    'as $(x, y, z, w)$, vector part first',
    'sous la forme $(x ;\\ y ;\\ z ;\\ w)$, partie vectorielle d’abord',
  );
const quatOf = (p: Params, key: string): Quat => p[key] as Quat;
const vecPart = (q: Quat): Vec3 => [q[0], q[1], q[2]];
const MINUS_Q = (lang: Lang, q = 'q') =>
  say(
    lang,
    `($-${q}$ is the same rotation and is just as right.)`,
    `($-${q}$ représente la même rotation : c’est tout aussi juste.)`,
  );

/** A unit axis with small integer coordinates written as such: (1, 2, 2)/3 as ⅓(1, 2, 2) ≈ (0.3333, …). */
function axisTex(n: Vec3, lang: Lang): string {
  const k = [1, 3, 5].find((d) => n.every((x) => Math.abs(x * d - Math.round(x * d)) < 1e-9)) ?? 1;
  return k === 1
    ? tt(n, lang)
    : `\\tfrac{1}{${k}}\\,${tt(
        n.map((x) => Math.round(x * k)),
        lang,
      )} \\approx ${tt(n, lang)}`;
}

const quatToAxisAngle: ExerciseText = {
  title: { en: 'Axis and angle of a quaternion', fr: 'Axe et angle d’un quaternion' },
  statement: (p, lang) =>
    say(
      lang,
      `The unit quaternion $$q = (x, y, z, w) = ${tt(quatOf(p, 'q'), lang)}$$ represents a rotation ${slide(lang, QUAT_SLIDE)}. Give its axis $n$ (a unit vector, 3 numbers) and its angle $\\theta$ in degrees.`,
      `Le quaternion unitaire $$q = (x ;\\ y ;\\ z ;\\ w) = ${tt(quatOf(p, 'q'), lang)}$$ représente une rotation ${slide(lang, QUAT_SLIDE)}. Donnez son axe $n$ (un vecteur unitaire, 3 nombres) et son angle $\\theta$ en degrés.`,
    ),
  hints: (_p, lang) => [
    say(
      lang,
      'The lecture writes a unit quaternion $q = (s, w) = (n \\sin\\frac{\\theta}{2}, \\cos\\frac{\\theta}{2})$: read $\\theta$ and $n$ off it.',
      'Le cours écrit un quaternion unitaire $q = (s ;\\ w) = (n \\sin\\frac{\\theta}{2} ;\\ \\cos\\frac{\\theta}{2})$ : il suffit d’y lire $\\theta$ et $n$.',
    ),
    say(
      lang,
      '$\\|s\\| = |\\sin\\frac{\\theta}{2}|$ and $w = \\cos\\frac{\\theta}{2}$, so $\\frac{\\theta}{2} = \\operatorname{atan2}(\\|s\\|, w)$ (more accurate than $\\arccos w$), and $n = s / \\|s\\|$.',
      '$\\|s\\| = |\\sin\\frac{\\theta}{2}|$ et $w = \\cos\\frac{\\theta}{2}$, donc $\\frac{\\theta}{2} = \\operatorname{atan2}(\\|s\\| ;\\ w)$ (plus précis que $\\arccos w$), et $n = s / \\|s\\|$.',
    ),
    say(
      lang,
      'Here: compute the length of the vector part $(x, y, z)$ first; if $w < 0$, you may take $-q$ first (the same rotation) to get $\\theta$ in $[0^\\circ, 180^\\circ]$.',
      'Ici : calculez d’abord la norme de la partie vectorielle $(x ;\\ y ;\\ z)$ ; si $w < 0$, vous pouvez d’abord prendre $-q$ (la même rotation) pour avoir $\\theta$ dans $[0^\\circ, 180^\\circ]$.',
    ),
  ],
  solution: (p, lang) => {
    const q = quatOf(p, 'q'),
      flip = q[3] < 0,
      u: Quat = flip ? quat.negate(q) : q,
      s = vecPart(u),
      sn = vec3.length(s);
    const { axis, angleDeg } = engineAnswer<AxisAngleAnswer>('quat-to-axis-angle', p);
    return [
      ...(flip
        ? [
            say(
              lang,
              `$w < 0$: take $-q = ${tt(u, lang)}$, the same rotation, so that $\\theta \\in [0^\\circ, 180^\\circ]$.`,
              `$w < 0$ : on prend $-q = ${tt(u, lang)}$, la même rotation, pour avoir $\\theta \\in [0^\\circ, 180^\\circ]$.`,
            ),
          ]
        : []),
      say(
        lang,
        `$s = ${tt(s, lang)}$, $\\|s\\| = ${tn(sn, lang)}$ and $w = ${tn(u[3], lang)}$: $$\\tfrac{\\theta}{2} = \\operatorname{atan2}(${tn(sn, lang)}${argSep(lang)}${tn(u[3], lang)}) = ${tdeg(Math.atan2(sn, u[3]) / DEG, lang)}.$$`,
        `$s = ${tt(s, lang)}$, $\\|s\\| = ${tn(sn, lang)}$ et $w = ${tn(u[3], lang)}$ : $$\\tfrac{\\theta}{2} = \\operatorname{atan2}(${tn(sn, lang)}${argSep(lang)}${tn(u[3], lang)}) = ${tdeg(Math.atan2(sn, u[3]) / DEG, lang)}.$$`,
      ),
      say(
        lang,
        `So $$n = s / \\|s\\| = ${tt(axis, lang)}, \\qquad \\theta = ${tdeg(angleDeg, lang)}.$$ $(-n, -\\theta)$ and $(n, \\theta + 360^\\circ)$ are the same rotation and are accepted too.`,
        `D’où $$n = s / \\|s\\| = ${tt(axis, lang)}, \\qquad \\theta = ${tdeg(angleDeg, lang)}.$$ $(-n ;\\ -\\theta)$ et $(n ;\\ \\theta + 360^\\circ)$ représentent la même rotation et sont acceptés aussi.`,
      ),
    ];
  },
  concept: (p) => ({ page: 'quaternions', query: { q1: urlNumbers(quatOf(p, 'q')) } }),
};

const quatProduct: ExerciseText = {
  title: { en: 'Product of two quaternions', fr: 'Produit de deux quaternions' },
  statement: (p, lang) =>
    say(
      lang,
      `Take $$\\begin{gathered}q_1 = ${tt(quatOf(p, 'q1'), lang)} \\\\ q_2 = ${tt(quatOf(p, 'q2'), lang)}\\end{gathered}$$ Compute the product $q_1 q_2$ ${slide(lang, QUAT_SLIDE)}, the rotation $q_2$ followed by $q_1$, ${XYZW(lang)}.`,
      `Soient $$\\begin{gathered}q_1 = ${tt(quatOf(p, 'q1'), lang)} \\\\ q_2 = ${tt(quatOf(p, 'q2'), lang)}\\end{gathered}$$ Calculez le produit $q_1 q_2$ ${slide(lang, QUAT_SLIDE)}, la rotation $q_2$ suivie de $q_1$, ${XYZW(lang)}.`,
    ),
  hints: (_p, lang) => [
    say(
      lang,
      'Split each quaternion into its vector part and its real part, $q = (s, w)$; the product is not commutative, so keep the order.',
      'Séparez chaque quaternion en partie vectorielle et partie réelle, $q = (s ;\\ w)$ ; le produit n’est pas commutatif : gardez l’ordre.',
    ),
    say(
      lang,
      '$q_1 q_2 = (w_1 s_2 + w_2 s_1 + s_1 \\times s_2,\\ w_1 w_2 - s_1 \\cdot s_2)$.',
      '$q_1 q_2 = (w_1 s_2 + w_2 s_1 + s_1 \\times s_2 ;\\ w_1 w_2 - s_1 \\cdot s_2)$.',
    ),
    say(
      lang,
      'Here: compute $s_1 \\times s_2$ and $s_1 \\cdot s_2$ first, then add up the vector part.',
      'Ici : calculez d’abord $s_1 \\times s_2$ et $s_1 \\cdot s_2$, puis faites la somme de la partie vectorielle.',
    ),
  ],
  solution: (p, lang) => {
    const q1 = quatOf(p, 'q1'),
      q2 = quatOf(p, 'q2'),
      s1 = vecPart(q1),
      s2 = vecPart(q2),
      w1 = q1[3],
      w2 = q2[3];
    const lin = vec3.add(vec3.scale(s2, w1), vec3.scale(s1, w2));
    return [
      say(
        lang,
        `$s_1 = ${tt(s1, lang)}$, $w_1 = ${tn(w1, lang)}$; $s_2 = ${tt(s2, lang)}$, $w_2 = ${tn(w2, lang)}$.`,
        `$s_1 = ${tt(s1, lang)}$, $w_1 = ${tn(w1, lang)}$ ; $s_2 = ${tt(s2, lang)}$, $w_2 = ${tn(w2, lang)}$.`,
      ),
      say(
        lang,
        `$$\\begin{gathered}w_1 s_2 + w_2 s_1 = ${tt(lin, lang)} \\\\ s_1 \\times s_2 = ${tt(vec3.cross(s1, s2), lang)}, \\quad s_1 \\cdot s_2 = ${tn(vec3.dot(s1, s2), lang)}\\end{gathered}$$`,
        `$$\\begin{gathered}w_1 s_2 + w_2 s_1 = ${tt(lin, lang)} \\\\ s_1 \\times s_2 = ${tt(vec3.cross(s1, s2), lang)}, \\quad s_1 \\cdot s_2 = ${tn(vec3.dot(s1, s2), lang)}\\end{gathered}$$`,
      ),
      say(
        lang,
        `So $$q_1 q_2 = ${tt(engineAnswer<number[]>('quat-product', p), lang)}.$$ ${MINUS_Q(lang, 'q_1 q_2')} $q_2 q_1$ would differ by $2\\,(s_1 \\times s_2, 0)$.`,
        `D’où $$q_1 q_2 = ${tt(engineAnswer<number[]>('quat-product', p), lang)}.$$ ${MINUS_Q(lang, 'q_1 q_2')} $q_2 q_1$ en différerait de $2\\,(s_1 \\times s_2 ;\\ 0)$.`,
      ),
    ];
  },
  concept: (p) => ({
    page: 'quaternions',
    query: { q1: urlNumbers(quatOf(p, 'q1')), q2: urlNumbers(quatOf(p, 'q2')) },
  }),
};

const rodrigues: ExerciseText = {
  title: { en: 'Rodrigues’ formula', fr: 'Formule de Rodrigues' },
  statement: (p, lang) =>
    say(
      lang,
      `Rotate $v = ${tt(vec3Of(p, 'v'), lang)}$ about the unit axis $n = ${axisTex(vec3Of(p, 'axis'), lang)}$ by $\\theta = ${tdeg(p.angleDeg as number, lang)}$ ${slide(lang, 'Rotation: Focus Axe Angle - Rodrigues')}. Give $v'$ (3 numbers).`,
      `Faites tourner $v = ${tt(vec3Of(p, 'v'), lang)}$ autour de l’axe unitaire $n = ${axisTex(vec3Of(p, 'axis'), lang)}$ d’un angle $\\theta = ${tdeg(p.angleDeg as number, lang)}$ ${slide(lang, 'Rotation: Focus Axe Angle - Rodrigues')}. Donnez $v'$ (3 nombres).`,
    ),
  hints: (_p, lang) => [
    say(
      lang,
      'Split $v$ into its part along $n$, which does not move, and its part perpendicular to $n$, which turns by $\\theta$ in the plane perpendicular to $n$.',
      'Décomposez $v$ en sa partie selon $n$, qui ne bouge pas, et sa partie orthogonale à $n$, qui tourne de $\\theta$ dans le plan orthogonal à $n$.',
    ),
    say(
      lang,
      "Rodrigues: $v' = \\cos\\theta\\, v + \\sin\\theta\\, n \\times v + (1 - \\cos\\theta)(v \\cdot n)\\, n$. (Through the matrix it is $R = \\cos\\theta\\, I + \\sin\\theta\\, K + (1 - \\cos\\theta)\\, n n^T$; the slide “Rotation: Focus Axe Angle en Matrice” labels $n n^T$ as $K^2$ under its brace, and the summary repeats it, but $K^2 = n n^T - I$.)",
      "Rodrigues : $v' = \\cos\\theta\\, v + \\sin\\theta\\, n \\times v + (1 - \\cos\\theta)(v \\cdot n)\\, n$. (Avec la matrice : $R = \\cos\\theta\\, I + \\sin\\theta\\, K + (1 - \\cos\\theta)\\, n n^T$ ; la diapositive « Rotation: Focus Axe Angle en Matrice » nomme $n n^T$ « $K^2$ » sous son accolade, et le résumé le reprend, mais $K^2 = n n^T - I$.)",
    ),
    say(
      lang,
      'Here: compute $v \\cdot n$ and $n \\times v$, then the three terms, and add them up.',
      'Ici : calculez $v \\cdot n$ et $n \\times v$, puis les trois termes, et additionnez-les.',
    ),
  ],
  solution: (p, lang) => {
    const n = vec3Of(p, 'axis'),
      v = vec3Of(p, 'v'),
      rad = (p.angleDeg as number) * DEG,
      c = Math.cos(rad),
      s = Math.sin(rad);
    const nv = vec3.dot(v, n),
      nxv = vec3.cross(n, v);
    return [
      say(
        lang,
        `$v \\cdot n = ${tn(nv, lang)}$, $n \\times v = ${tt(nxv, lang)}$, $\\cos\\theta = ${tn(c, lang)}$, $\\sin\\theta = ${tn(s, lang)}$.`,
        `$v \\cdot n = ${tn(nv, lang)}$, $n \\times v = ${tt(nxv, lang)}$, $\\cos\\theta = ${tn(c, lang)}$, $\\sin\\theta = ${tn(s, lang)}$.`,
      ),
      say(
        lang,
        `The three terms: $$\\begin{gathered}\\cos\\theta\\, v = ${tt(vec3.scale(v, c), lang)} \\\\ \\sin\\theta\\, n \\times v = ${tt(vec3.scale(nxv, s), lang)} \\\\ (1 - \\cos\\theta)(v \\cdot n)\\, n = ${tt(vec3.scale(n, (1 - c) * nv), lang)}\\end{gathered}$$`,
        `Les trois termes : $$\\begin{gathered}\\cos\\theta\\, v = ${tt(vec3.scale(v, c), lang)} \\\\ \\sin\\theta\\, n \\times v = ${tt(vec3.scale(nxv, s), lang)} \\\\ (1 - \\cos\\theta)(v \\cdot n)\\, n = ${tt(vec3.scale(n, (1 - c) * nv), lang)}\\end{gathered}$$`,
      ),
      say(
        lang,
        `Their sum: $$v' = ${tt(engineAnswer<number[]>('rodrigues', p), lang)}.$$`,
        `Leur somme : $$v' = ${tt(engineAnswer<number[]>('rodrigues', p), lang)}.$$`,
      ),
    ];
  },
  concept: (p) => ({
    page: 'axis-angle',
    query: {
      axis: urlNumbers(vec3Of(p, 'axis')),
      angle: urlNumbers([p.angleDeg as number]),
      v: urlNumbers(vec3Of(p, 'v')),
    },
  }),
};

const rotationBetween: ExerciseText = {
  title: { en: 'Rotation between two vectors', fr: 'Rotation entre deux vecteurs' },
  statement: (p, lang) =>
    say(
      lang,
      `Take $$u_1 = ${tt(vec3Of(p, 'u1'), lang)}, \\quad u_2 = ${tt(vec3Of(p, 'u2'), lang)}.$$ Give the unit quaternion of the smallest rotation that takes the direction of $u_1$ to the direction of $u_2$ ${slide(lang, 'Rotation: Focus Axe Angle')}, ${XYZW(lang)}. The vectors are not unit.`,
      `Soient $$u_1 = ${tt(vec3Of(p, 'u1'), lang)}, \\quad u_2 = ${tt(vec3Of(p, 'u2'), lang)}.$$ Donnez le quaternion unitaire de la plus petite rotation qui amène la direction de $u_1$ sur celle de $u_2$ ${slide(lang, 'Rotation: Focus Axe Angle')}, ${XYZW(lang)}. Les vecteurs ne sont pas unitaires.`,
    ),
  hints: (_p, lang) => [
    say(
      lang,
      'The smallest rotation turns in the plane of $u_1$ and $u_2$: its axis is perpendicular to both, its angle is the angle between them.',
      'La plus petite rotation tourne dans le plan de $u_1$ et $u_2$ : son axe est orthogonal aux deux, son angle est l’angle entre eux.',
    ),
    say(
      lang,
      'With unit vectors: $n = \\frac{u_1 \\times u_2}{\\|u_1 \\times u_2\\|}$, $\\theta = \\arccos(u_1 \\cdot u_2)$, then $q = (n \\sin\\frac{\\theta}{2}, \\cos\\frac{\\theta}{2})$.',
      'Avec des vecteurs unitaires : $n = \\frac{u_1 \\times u_2}{\\|u_1 \\times u_2\\|}$, $\\theta = \\arccos(u_1 \\cdot u_2)$, puis $q = (n \\sin\\frac{\\theta}{2} ;\\ \\cos\\frac{\\theta}{2})$.',
    ),
    say(
      lang,
      'Here: normalize $u_1$ and $u_2$ first — the lecture’s formulas assume unit vectors.',
      'Ici : normalisez d’abord $u_1$ et $u_2$ — les formules du cours supposent des vecteurs unitaires.',
    ),
  ],
  solution: (p, lang) => {
    const u1 = vec3Of(p, 'u1'),
      u2 = vec3Of(p, 'u2'),
      a = vec3.normalize(u1),
      b = vec3.normalize(u2),
      c = vec3.cross(a, b);
    const cos = vec3.dot(a, b),
      thetaDeg = Math.acos(cos) / DEG;
    return [
      say(
        lang,
        `$\\|u_1\\| = ${tn(vec3.length(u1), lang)}$, $\\|u_2\\| = ${tn(vec3.length(u2), lang)}$: $$\\hat u_1 = ${tt(a, lang)}, \\quad \\hat u_2 = ${tt(b, lang)}.$$`,
        `$\\|u_1\\| = ${tn(vec3.length(u1), lang)}$, $\\|u_2\\| = ${tn(vec3.length(u2), lang)}$ : $$\\hat u_1 = ${tt(a, lang)}, \\quad \\hat u_2 = ${tt(b, lang)}.$$`,
      ),
      say(
        lang,
        `$\\hat u_1 \\times \\hat u_2 = ${tt(c, lang)}$, of length $${tn(vec3.length(c), lang)}$, so $n = ${tt(vec3.normalize(c), lang)}$; $\\hat u_1 \\cdot \\hat u_2 = ${tn(cos, lang)}$, so $\\theta = ${tdeg(thetaDeg, lang)}$.`,
        `$\\hat u_1 \\times \\hat u_2 = ${tt(c, lang)}$, de norme $${tn(vec3.length(c), lang)}$, donc $n = ${tt(vec3.normalize(c), lang)}$ ; $\\hat u_1 \\cdot \\hat u_2 = ${tn(cos, lang)}$, donc $\\theta = ${tdeg(thetaDeg, lang)}$.`,
      ),
      say(
        lang,
        `$\\frac{\\theta}{2} = ${tdeg(thetaDeg / 2, lang)}$: $\\sin\\frac{\\theta}{2} = ${tn(Math.sin((thetaDeg / 2) * DEG), lang)}$, $\\cos\\frac{\\theta}{2} = ${tn(Math.cos((thetaDeg / 2) * DEG), lang)}$, so $$q = ${tt(engineAnswer<number[]>('rotation-between', p), lang)}.$$ ${MINUS_Q(lang)} Any further twist about $u_2$ would still take $u_1$ to $u_2$, but with a larger angle.`,
        `$\\frac{\\theta}{2} = ${tdeg(thetaDeg / 2, lang)}$ : $\\sin\\frac{\\theta}{2} = ${tn(Math.sin((thetaDeg / 2) * DEG), lang)}$, $\\cos\\frac{\\theta}{2} = ${tn(Math.cos((thetaDeg / 2) * DEG), lang)}$, d’où $$q = ${tt(engineAnswer<number[]>('rotation-between', p), lang)}.$$ ${MINUS_Q(lang)} Un twist supplémentaire autour de $u_2$ amènerait encore $u_1$ sur $u_2$, mais avec un angle plus grand.`,
      ),
    ];
  },
  concept: (p) => ({
    page: 'axis-angle',
    query: { u1: urlNumbers(vec3Of(p, 'u1')), u2: urlNumbers(vec3Of(p, 'u2')), view: 'between' },
  }),
};

const slerp: ExerciseText = {
  title: { en: 'SLERP between two quaternions', fr: 'SLERP entre deux quaternions' },
  statement: (p, lang) =>
    say(
      lang,
      `Take $$\\begin{gathered}q_1 = ${tt(quatOf(p, 'q1'), lang)} \\\\ q_2 = ${tt(quatOf(p, 'q2'), lang)}\\end{gathered}$$ Give the SLERP interpolation of $q_1$ and $q_2$ at $t = ${tn(p.t as number, lang)}$, along the shortest path ${slide(lang, 'Interpolation de Quaternions - SLERP')}, ${XYZW(lang)}.`,
      `Soient $$\\begin{gathered}q_1 = ${tt(quatOf(p, 'q1'), lang)} \\\\ q_2 = ${tt(quatOf(p, 'q2'), lang)}\\end{gathered}$$ Donnez l’interpolation SLERP de $q_1$ et $q_2$ en $t = ${tn(p.t as number, lang)}$, par le chemin le plus court ${slide(lang, 'Interpolation de Quaternions - SLERP')}, ${XYZW(lang)}.`,
    ),
  hints: (_p, lang) => [
    say(
      lang,
      '$q$ and $-q$ are the same rotation but not the same path: check which of $q_2$ and $-q_2$ is nearer to $q_1$ before interpolating.',
      '$q$ et $-q$ sont la même rotation, mais pas le même chemin : regardez lequel de $q_2$ et $-q_2$ est le plus proche de $q_1$ avant d’interpoler.',
    ),
    say(
      lang,
      'If $q_1 \\cdot q_2 < 0$, replace $q_2$ by $-q_2$; then $q(t) = \\frac{\\sin((1-t)\\Omega)}{\\sin\\Omega}\\, q_1 + \\frac{\\sin(t\\Omega)}{\\sin\\Omega}\\, q_2$ with $\\cos\\Omega = q_1 \\cdot q_2$.',
      'Si $q_1 \\cdot q_2 < 0$, remplacez $q_2$ par $-q_2$ ; puis $q(t) = \\frac{\\sin((1-t)\\Omega)}{\\sin\\Omega}\\, q_1 + \\frac{\\sin(t\\Omega)}{\\sin\\Omega}\\, q_2$ avec $\\cos\\Omega = q_1 \\cdot q_2$.',
    ),
    say(
      lang,
      'Here: compute the dot product of the four components first; it decides the sign of $q_2$ and gives $\\Omega$.',
      'Ici : calculez d’abord le produit scalaire des quatre composantes ; il décide du signe de $q_2$ et donne $\\Omega$.',
    ),
  ],
  solution: (p, lang) => {
    const q1 = quatOf(p, 'q1'),
      q2 = quatOf(p, 'q2'),
      t = p.t as number,
      d = quat.dot(q1, q2);
    const near = d < 0 ? quat.negate(q2) : q2,
      omega = Math.acos(Math.abs(d)),
      so = Math.sin(omega);
    return [
      d < 0
        ? say(
            lang,
            `$q_1 \\cdot q_2 = ${tn(d, lang)} < 0$: the short way goes to $-q_2 = ${tt(near, lang)}$, which replaces $q_2$.`,
            `$q_1 \\cdot q_2 = ${tn(d, lang)} < 0$ : le chemin court va vers $-q_2 = ${tt(near, lang)}$, qui remplace $q_2$.`,
          )
        : say(
            lang,
            `$q_1 \\cdot q_2 = ${tn(d, lang)} \\geq 0$: $q_2$ is already on the short way.`,
            `$q_1 \\cdot q_2 = ${tn(d, lang)} \\geq 0$ : $q_2$ est déjà du bon côté.`,
          ),
      say(
        lang,
        `$\\cos\\Omega = ${tn(Math.abs(d), lang)}$, so $\\Omega = ${tdeg(omega / DEG, lang)}$ and $\\sin\\Omega = ${tn(so, lang)}$.`,
        `$\\cos\\Omega = ${tn(Math.abs(d), lang)}$, donc $\\Omega = ${tdeg(omega / DEG, lang)}$ et $\\sin\\Omega = ${tn(so, lang)}$.`,
      ),
      say(
        lang,
        `The weights at $t = ${tn(t, lang)}$: $$\\frac{\\sin((1-t)\\Omega)}{\\sin\\Omega} = ${tn(Math.sin((1 - t) * omega) / so, lang)}, \\quad \\frac{\\sin(t\\Omega)}{\\sin\\Omega} = ${tn(Math.sin(t * omega) / so, lang)}.$$`,
        `Les poids en $t = ${tn(t, lang)}$ : $$\\frac{\\sin((1-t)\\Omega)}{\\sin\\Omega} = ${tn(Math.sin((1 - t) * omega) / so, lang)}, \\quad \\frac{\\sin(t\\Omega)}{\\sin\\Omega} = ${tn(Math.sin(t * omega) / so, lang)}.$$`,
      ),
      say(
        lang,
        `So $$q(t) = ${tt(engineAnswer<number[]>('slerp', p), lang)}.$$ ${MINUS_Q(lang, 'q(t)')}`,
        `D’où $$q(t) = ${tt(engineAnswer<number[]>('slerp', p), lang)}.$$ ${MINUS_Q(lang, 'q(t)')}`,
      ),
    ];
  },
  // the interpolation page takes the two ends as Euler angles; with the shortest path on, q₂'s sign does not matter
  concept: (p) => ({
    page: 'interpolation',
    query: {
      conv: 'XYZ',
      from: urlNumbers(eulerDegOf(mat3.fromQuat(quatOf(p, 'q1')), 'XYZ')),
      to: urlNumbers(eulerDegOf(mat3.fromQuat(quatOf(p, 'q2')), 'XYZ')),
      t: urlNumbers([p.t as number]),
      shortest: '1',
    },
  }),
};

/** x² as TeX, a negative x in parentheses: (−0.6)². */
const square = (x: number, lang: Lang) => (x < 0 ? `(${tn(x, lang)})^2` : `${tn(x, lang)}^2`);

const arcballProject: ExerciseText = {
  title: { en: 'ArcBall projection', fr: 'Projection ArcBall' },
  statement: (p, lang) =>
    say(
      lang,
      `The cursor is at $p = ${tt(p.p as number[], lang)}$ in normalized screen units (the unit circle is the ball’s outline). Give $\\mathrm{ProjectionArcBall}(p)$, the lecture’s projection ${slide(lang, 'Interaction avec la caméra - Métaphore ArcBall / Trackball', true)}, not normalized: 3 numbers.`,
      `Le curseur est en $p = ${tt(p.p as number[], lang)}$, en coordonnées écran normalisées (le cercle unité est le contour de la boule). Donnez $\\mathrm{ProjectionArcBall}(p)$, la projection du cours ${slide(lang, 'Interaction avec la caméra - Métaphore ArcBall / Trackball', true)}, non normalisée : 3 nombres.`,
    ),
  hints: (_p, lang) => [
    say(
      lang,
      'The cursor is lifted onto a surface over the screen: the sphere near the centre, a hyperbola further out, so that every point of the screen has a height.',
      'Le curseur est relevé sur une surface au-dessus de l’écran : la sphère près du centre, une hyperbole plus loin, pour que tout point de l’écran ait une hauteur.',
    ),
    say(
      lang,
      '$d = \\|p\\|$; if $d < 1/\\sqrt{2}$, $q = (p, \\sqrt{1 - d^2})$, else $q = (p, \\frac{1}{2d})$.',
      '$d = \\|p\\|$ ; si $d < 1/\\sqrt{2}$, $q = (p ;\\ \\sqrt{1 - d^2})$, sinon $q = (p ;\\ \\frac{1}{2d})$.',
    ),
    say(
      lang,
      `Here: compute $d$ and compare it with $1/\\sqrt{2} \\approx ${tn(Math.SQRT1_2, lang)}$.`,
      `Ici : calculez $d$ et comparez-le à $1/\\sqrt{2} \\approx ${tn(Math.SQRT1_2, lang)}$.`,
    ),
  ],
  solution: (p, lang) => {
    const [x, y] = p.p as [number, number],
      d = Math.hypot(x, y),
      sphere = d < Math.SQRT1_2;
    const answer = engineAnswer<number[]>('arcball-project', p);
    const height = sphere ? `\\sqrt{1 - d^2} = ${tn(answer[2]!, lang)}` : `\\frac{1}{2d} = ${tn(answer[2]!, lang)}`;
    const between = !sphere && d < 1;
    return [
      `$d = \\sqrt{${square(x, lang)} + ${square(y, lang)}} = ${tn(d, lang)}$.`,
      sphere
        ? say(
            lang,
            `$d < 1/\\sqrt{2}$: the sphere, $z = ${height}$.`,
            `$d < 1/\\sqrt{2}$ : la sphère, $z = ${height}$.`,
          )
        : say(
            lang,
            `$d \\geq 1/\\sqrt{2}$: the hyperbola, $z = ${height}$.${between ? ` (The sphere alone would give $\\sqrt{1 - d^2} = ${tn(Math.sqrt(1 - d * d), lang)}$: the lecture switches to the hyperbola at $1/\\sqrt{2}$, where both give $1/\\sqrt{2}$.)` : ' (The sphere has no point there: $d > 1$.)'}`,
            `$d \\geq 1/\\sqrt{2}$ : l’hyperbole, $z = ${height}$.${between ? ` (La sphère seule donnerait $\\sqrt{1 - d^2} = ${tn(Math.sqrt(1 - d * d), lang)}$ : le cours passe à l’hyperbole en $1/\\sqrt{2}$, où les deux donnent $1/\\sqrt{2}$.)` : ' (La sphère n’a pas de point ici : $d > 1$.)'}`,
          ),
      say(
        lang,
        `So $$\\mathrm{ProjectionArcBall}(p) = ${tt(answer, lang)},$$ not normalized (the ArcBall normalizes it before taking the rotation between two such points).`,
        `D’où $$\\mathrm{ProjectionArcBall}(p) = ${tt(answer, lang)},$$ non normalisé (l’ArcBall le normalise avant de prendre la rotation entre deux de ces points).`,
      ),
    ];
  },
  concept: (p) => ({ page: 'arcball', query: { p1: urlNumbers(p.p as number[]), mode: 'arcball' } }),
};

export const ROTATION_TEXTS: Readonly<Record<string, ExerciseText>> = {
  'quat-to-axis-angle': quatToAxisAngle,
  'quat-product': quatProduct,
  rodrigues,
  'rotation-between': rotationBetween,
  slerp,
  'arcball-project': arcballProject,
};
