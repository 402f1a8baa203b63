/**
 * The texts of the rotation exercises beyond the contract (src/exercises/more-rotations.ts): each
 * statement with the instance's numbers, hints without them, and a solution whose last step is the
 * engine's own answer. Where the lecture's slides have a slip (the first Euler slide's transposed
 * R_x and R_z, the K² under n nᵀ on “Axe Angle en Matrice”, repeated in the summary) the text uses the correct form and
 * says how it relates.
 */
import { DEG, euler, mat3, quat, vec3, type EulerConvention, type Mat3, type Quat, type Vec3 } from '../../../math';
import { chunk, toRad } from '../../../exercises/catalog';
import { lerp4, lockSign, MORE_ROTATIONS, nearSide, unitOf } from '../../../exercises/more-rotations';
import { urlNumbers } from '../../../ui/url';
import type { Lang } from '../../../i18n';
import { tdeg, tm, tmFlat, tn, tt } from './format';
import type { ExerciseText, Params } from './types';

const ANGLES = ['\\alpha', '\\beta', '\\gamma'] as const;
const answerOf = (id: string, p: Params) => MORE_ROTATIONS.find((d) => d.id === id)!.answer(p) as number[];
const by = (lang: Lang, en: string, fr: string) => (lang === 'fr' ? fr : en);
const sep = (lang: Lang) => (lang === 'fr' ? ' ;\\ ' : ',\\ ');
/** Angles in degrees as a tuple: (30°, 90°, 0°). */
const tdegs = (values: readonly number[], lang: Lang) => `(${values.map((x) => tdeg(x, lang)).join(sep(lang))})`;
/** Entry k of a row-major 3×3 matrix as the lecture indexes it: R_{13}. */
const entry = (k: number) => `R_{${Math.floor(k / 3) + 1}${(k % 3) + 1}}`;
const signed = (s: number, tex: string) => (s < 0 ? `-${tex}` : tex);

// ---- Euler conventions in words ----

const letters = (conv: EulerConvention) => [...conv.toLowerCase()] as [string, string, string];
const intrinsic = (conv: EulerConvention) => conv === conv.toUpperCase();
/** The factors in the product's order: intrinsic R₁(α) R₂(β) R₃(γ), extrinsic R₃(γ) R₂(β) R₁(α). */
function factors(conv: EulerConvention): { letter: string; index: 0 | 1 | 2 }[] {
  const l = letters(conv);
  const inOrder = [
    { letter: l[0], index: 0 as const },
    { letter: l[1], index: 1 as const },
    { letter: l[2], index: 2 as const },
  ];
  return intrinsic(conv) ? inOrder : inOrder.reverse();
}
const factorTex = (f: { letter: string; index: number }) => `R_${f.letter}(${ANGLES[f.index]!})`;
const productTex = (conv: EulerConvention) => factors(conv).map(factorTex).join('\\,');

function convWords(conv: EulerConvention, lang: Lang): string {
  const [a, b, c] = letters(conv).map((l) => `$${l}$`);
  if (intrinsic(conv)) {
    return by(
      lang,
      `${conv}, intrinsic (rotating axes): $\\alpha$ about ${a}, then $\\beta$ about the new ${b}, then $\\gamma$ about the new ${c}, that is $R = ${productTex(conv)}$`,
      `${conv} intrinsèque (axes mobiles) : $\\alpha$ autour de ${a}, puis $\\beta$ autour du nouvel axe ${b}, puis $\\gamma$ autour du nouvel axe ${c}, soit $R = ${productTex(conv)}$`,
    );
  }
  return by(
    lang,
    `${conv}, extrinsic (fixed axes): $\\alpha$ about ${a}, then $\\beta$ about the fixed ${b}, then $\\gamma$ about the fixed ${c}, that is $R = ${productTex(conv)}$`,
    `${conv} extrinsèque (axes fixes) : $\\alpha$ autour de ${a}, puis $\\beta$ autour de l’axe fixe ${b}, puis $\\gamma$ autour de l’axe fixe ${c}, soit $R = ${productTex(conv)}$`,
  );
}

const ELEMENTARY: Record<string, (angle: number) => Mat3> = { x: mat3.rotationX, y: mat3.rotationY, z: mat3.rotationZ };
const rowsOf = (m: Mat3 | readonly number[]) => chunk([...m], 3);
const matrixParam = (p: Params) => mat3.fromRows(chunk(p.R as number[], 3));

/**
 * The unit axis as typed from its integer direction: (1, 2, 2)/3 rather than 0.3333…; the axis itself when it has none.
 */
function axisTex(n: Vec3, lang: Lang): string {
  for (let k = 1; k <= 9; k++) {
    const scaled = n.map((x) => x * k);
    if (scaled.every((x) => Math.abs(x - Math.round(x)) < 1e-9))
      return k === 1 ? tt(scaled, lang) : `\\tfrac{1}{${k}}\\,${tt(scaled.map(Math.round), lang)}`;
  }
  return tt(n, lang);
}

const askRows = (lang: Lang) =>
  by(lang, 'Give $R$ row by row; 4 decimals are enough.', 'Donnez $R$ ligne par ligne ; 4 décimales suffisent.');
const quatForm = (lang: Lang) => by(lang, '$(x,\\ y,\\ z,\\ w)$', '$(x ;\\ y ;\\ z ;\\ w)$');

const eulerToMatrix: ExerciseText = {
  title: { en: 'Euler angles to a matrix', fr: 'Des angles d’Euler à la matrice' },
  statement: (p, lang) => {
    const [a, b, c] = p.anglesDeg as Vec3;
    const values = `$\\alpha = ${tdeg(a, lang)}$, $\\beta = ${tdeg(b, lang)}$, $\\gamma = ${tdeg(c, lang)}$`;
    return by(
      lang,
      `Convention ${convWords(p.conv as EulerConvention, lang)}. With ${values}, compute the rotation matrix $R$ (active rotations, column vectors: $v' = R v$). ${askRows(lang)}`,
      `Convention ${convWords(p.conv as EulerConvention, lang)}. Pour ${values}, calculez la matrice de rotation $R$ (rotations actives, vecteurs colonnes : $v' = R v$). ${askRows(lang)}`,
    );
  },
  hints: (_p, lang) => {
    const rx =
      '$R_x(\\alpha) = \\begin{pmatrix}1 & 0 & 0 \\\\ 0 & \\cos\\alpha & -\\sin\\alpha \\\\ 0 & \\sin\\alpha & \\cos\\alpha\\end{pmatrix}$';
    return [
      by(
        lang,
        `Write the three elementary rotations in their active form, e.g. ${rx}. The first slide on Euler angles prints $R_x$ and $R_z$ transposed (their passive form, which turns the frame); the gimbal-lock slide has the active ones.`,
        `Écrivez les trois rotations élémentaires sous leur forme active, par exemple ${rx}. La première diapositive sur les angles d’Euler imprime $R_x$ et $R_z$ transposées (leur forme passive, qui fait tourner le repère) ; celle du gimbal lock donne les formes actives.`,
      ),
      by(
        lang,
        'Upper case (intrinsic, rotating axes): the matrices in the order of the letters, $R = R_1 R_2 R_3$. Lower case (extrinsic, fixed axes): the same matrices in the reverse order, $R = R_3 R_2 R_1$. The right-hand factor acts first.',
        'Majuscules (intrinsèque, axes mobiles) : les matrices dans l’ordre des lettres, $R = R_1 R_2 R_3$. Minuscules (extrinsèque, axes fixes) : les mêmes matrices dans l’ordre inverse, $R = R_3 R_2 R_1$. C’est le facteur de droite qui agit en premier.',
      ),
      by(
        lang,
        'Multiply two factors at a time, then check the result: orthonormal rows and columns, $\\det R = 1$.',
        'Multipliez les facteurs deux par deux, puis vérifiez le résultat : lignes et colonnes orthonormées, $\\det R = 1$.',
      ),
    ];
  },
  solution: (p, lang) => {
    const conv = p.conv as EulerConvention,
      angles = toRad(p.anglesDeg as Vec3);
    const fs = factors(conv),
      ms = fs.map((f) => ELEMENTARY[f.letter]!(angles[f.index]));
    const shown = fs.map((f, i) => `$$${factorTex(f)} = ${tm(rowsOf(ms[i]!), lang)}$$`).join('');
    const left = mat3.multiply(ms[0]!, ms[1]!);
    return [
      by(
        lang,
        `The three factors, in their active form: ${shown}`,
        `Les trois facteurs, sous leur forme active : ${shown}`,
      ),
      by(
        lang,
        `In the convention’s order, $R = ${productTex(conv)}$: first the two left-hand factors, $$${factorTex(fs[0]!)}\\,${factorTex(fs[1]!)} = ${tm(rowsOf(left), lang)}$$`,
        `Dans l’ordre de la convention, $R = ${productTex(conv)}$ : d’abord les deux facteurs de gauche, $$${factorTex(fs[0]!)}\\,${factorTex(fs[1]!)} = ${tm(rowsOf(left), lang)}$$`,
      ),
      by(lang, 'then the third one, on the right:', 'puis le troisième, à droite :') +
        ` $$R = ${tmFlat(answerOf('euler-to-matrix', p), lang)}$$`,
    ];
  },
  concept: (p) => ({
    page: 'representations',
    query: { conv: p.conv as string, euler: urlNumbers(p.anglesDeg as number[]) },
  }),
};

/**
 * Where the cosine and the sine of φ sit at the lock: R(φ) = A cos φ + B sin φ entry by entry, read at φ = 0 and 90°.
 */
function lockEntries(
  conv: EulerConvention,
  betaDeg: number,
): { cos: number; cosSign: number; sin: number; sinSign: number } {
  const at = (phiDeg: number) => mat3.fromEuler([phiDeg * DEG, betaDeg * DEG, 0], conv);
  const A = at(0),
    B = at(90);
  const near = (x: number, y: number) => Math.abs(x - y) < 1e-9;
  const cos = [...A].findIndex((a, k) => near(Math.abs(a), 1) && near(B[k]!, 0));
  const sin = [...A].findIndex((a, k) => near(a, 0) && near(Math.abs(B[k]!), 1));
  return { cos, cosSign: Math.sign(A[cos]!), sin, sinSign: Math.sign(B[sin]!) };
}

const matrixToEulerAtLock: ExerciseText = {
  title: { en: 'A matrix back to Euler angles, at gimbal lock', fr: 'Retrouver les angles d’Euler au gimbal lock' },
  statement: (p, lang) =>
    by(
      lang,
      `This rotation matrix is at gimbal lock for the convention ${convWords(p.conv as EulerConvention, lang)}: $$R = ${tmFlat(p.R as number[], lang)}$$ Find angles $(\\alpha,\\ \\beta,\\ \\gamma)$, in degrees, that give $R$. The solution is not unique: at the lock infinitely many triples give the same matrix. Give any one of them.`,
      `Cette matrice de rotation est en gimbal lock (blocage de cardan) pour la convention ${convWords(p.conv as EulerConvention, lang)} : $$R = ${tmFlat(p.R as number[], lang)}$$ Trouvez des angles $(\\alpha ;\\ \\beta ;\\ \\gamma)$, en degrés, qui donnent $R$. La solution n’est pas unique : au blocage, une infinité de triplets donnent la même matrice. Donnez-en un.`,
    ),
  hints: (_p, lang) => [
    by(
      lang,
      'Start with the middle angle: one entry of $R$ depends on $\\beta$ alone. Tait-Bryan angles: the entry at the row of one outer axis and the column of the other is $\\pm\\sin\\beta$. Proper Euler angles: the diagonal entry of the outer axis is $\\cos\\beta$.',
      'Commencez par l’angle du milieu : un coefficient de $R$ ne dépend que de $\\beta$. Angles de Tait-Bryan : celui qui croise la ligne d’un axe extrême et la colonne de l’autre vaut $\\pm\\sin\\beta$. Angles d’Euler propres : le coefficient diagonal de l’axe extrême vaut $\\cos\\beta$.',
    ),
    by(
      lang,
      'At the lock the first and the third rotations turn about the same axis (perhaps in opposite directions): $R$ depends only on $\\alpha + \\gamma$ or on $\\alpha - \\gamma$, as the lecture’s $R_x(\\alpha)\\,R_y(\\pi/2)\\,R_z(\\gamma)$ depends only on $\\alpha + \\gamma$. One degree of freedom is lost.',
      'Au blocage, la première et la troisième rotation se font autour du même axe (éventuellement en sens opposés) : $R$ ne dépend plus que de $\\alpha + \\gamma$ ou de $\\alpha - \\gamma$, comme l’exemple du cours $R_x(\\alpha)\\,R_y(\\pi/2)\\,R_z(\\gamma)$ ne dépend que de $\\alpha + \\gamma$. On a perdu un degré de liberté.',
    ),
    by(
      lang,
      'Choose $\\gamma = 0$; read the cosine and the sine of the remaining angle in two entries of $R$, then take $\\operatorname{atan2}$.',
      'Prenez $\\gamma = 0$ ; lisez le cosinus et le sinus de l’angle restant dans deux coefficients de $R$, puis prenez $\\operatorname{atan2}$.',
    ),
  ],
  solution: (p, lang) => {
    const conv = p.conv as EulerConvention,
      R = matrixParam(p),
      answer = answerOf('matrix-to-euler-at-lock', p);
    const [phi, beta] = answer as [number, number, number];
    const l = letters(conv).map((x) => 'xyz'.indexOf(x));
    const proper = euler.conventionInfo(conv).properEuler;
    // the entry that depends on β alone: (first, last) intrinsic, (last, first) extrinsic; (first, first) for proper
    // Euler
    const k = proper ? l[0]! * 4 : intrinsic(conv) ? l[0]! * 3 + l[2]! : l[2]! * 3 + l[0]!;
    const betaSign = proper ? 1 : Math.sign(mat3.fromEuler([0, 30 * DEG, 0], conv)[k]!);
    const middle = `$${entry(k)} = ${signed(betaSign, proper ? '\\cos\\beta' : '\\sin\\beta')} = ${tn(R[k]!, lang)}$`;
    const s = lockSign(conv, beta),
      combination = `\\varphi = \\alpha ${s > 0 ? '+' : '-'} \\gamma`;
    const e = lockEntries(conv, beta);
    const sinPhi = R[e.sin]! * e.sinSign,
      cosPhi = R[e.cos]! * e.cosSign;
    const read =
      `$${entry(e.sin)} = ${signed(e.sinSign, '\\sin\\varphi')} = ${tn(R[e.sin]!, lang)}$` +
      by(lang, ' and ', ' et ') +
      `$${entry(e.cos)} = ${signed(e.cosSign, '\\cos\\varphi')} = ${tn(R[e.cos]!, lang)}$`;
    const atan = `$\\varphi = \\operatorname{atan2}(${tn(sinPhi, lang)}${sep(lang)}${tn(cosPhi, lang)}) = ${tdeg(phi, lang)}$`;
    const other = tdegs([phi - s * 20, beta, 20], lang);
    return [
      by(
        lang,
        `The middle angle: ${middle}, so $\\beta = ${tdeg(beta, lang)}$.`,
        `L’angle du milieu : ${middle}, donc $\\beta = ${tdeg(beta, lang)}$.`,
      ),
      by(
        lang,
        `At $\\beta = ${tdeg(beta, lang)}$ the matrix depends only on $${combination}$. Two of its entries: ${read}, so ${atan}.`,
        `En $\\beta = ${tdeg(beta, lang)}$, la matrice ne dépend plus que de $${combination}$. Deux de ses coefficients : ${read}, donc ${atan}.`,
      ),
      by(
        lang,
        `Every split of $\\varphi$ gives $R$, e.g. $${other}$. With $\\gamma = 0$, $\\alpha = \\varphi$: $$(\\alpha,\\ \\beta,\\ \\gamma) = ${tdegs(answer, lang)}$$`,
        `Tout partage de $\\varphi$ donne $R$, par exemple $${other}$. Avec $\\gamma = 0$, $\\alpha = \\varphi$ : $$(\\alpha ;\\ \\beta ;\\ \\gamma) = ${tdegs(answer, lang)}$$`,
      ),
    ];
  },
  concept: (p) => ({
    page: 'euler',
    query: { conv: p.conv as string, euler: urlNumbers(answerOf('matrix-to-euler-at-lock', p)) },
  }),
};

const axisAngleToMatrix: ExerciseText = {
  title: { en: 'Axis-angle to a matrix (Rodrigues)', fr: 'De l’axe-angle à la matrice (Rodrigues)' },
  statement: (p, lang) => {
    const given = `$\\theta = ${tdeg(p.angleDeg as number, lang)}$`,
      axis = `$n = ${axisTex(p.axis as Vec3, lang)}$`;
    return by(
      lang,
      `Compute the matrix $R(n, \\theta)$ of the rotation of angle ${given} about the unit axis ${axis}. ${askRows(lang)}`,
      `Calculez la matrice $R(n, \\theta)$ de la rotation d’angle ${given} autour de l’axe unitaire ${axis}. ${askRows(lang)}`,
    );
  },
  hints: (_p, lang) => [
    by(
      lang,
      'Write $K$, the matrix of the cross product ($K v = n \\times v$), and $n n^\\top$, from the components of $n$.',
      'Écrivez $K$, la matrice du produit vectoriel ($K v = n \\times v$), et $n n^\\top$, à partir des composantes de $n$.',
    ),
    by(
      lang,
      '$R = \\cos\\theta\\, I + \\sin\\theta\\, K + (1 - \\cos\\theta)\\, n n^\\top$. The slide “Rotation: Focus Axe Angle en Matrice” labels the last matrix $K^2$ under its brace (the summary repeats it), but $K^2 = n n^\\top - I$: with $K^2$ the formula is $R = I + \\sin\\theta\\, K + (1 - \\cos\\theta)\\, K^2$. The slides’ full matrices are right.',
      '$R = \\cos\\theta\\, I + \\sin\\theta\\, K + (1 - \\cos\\theta)\\, n n^\\top$. La diapositive « Rotation: Focus Axe Angle en Matrice » nomme la dernière matrice $K^2$ sous son accolade (le résumé le reprend), mais $K^2 = n n^\\top - I$ : avec $K^2$, la formule devient $R = I + \\sin\\theta\\, K + (1 - \\cos\\theta)\\, K^2$. Les matrices développées des diapositives, elles, sont justes.',
    ),
    by(
      lang,
      'Check: $R n = n$ (the axis does not move) and $\\operatorname{tr} R = 1 + 2\\cos\\theta$.',
      'Vérifiez : $R n = n$ (l’axe ne bouge pas) et $\\operatorname{tr} R = 1 + 2\\cos\\theta$.',
    ),
  ],
  solution: (p, lang) => {
    const n = p.axis as Vec3,
      theta = (p.angleDeg as number) * DEG;
    const trig = `$\\cos\\theta = ${tn(Math.cos(theta), lang)}$, $\\sin\\theta = ${tn(Math.sin(theta), lang)}$, $1 - \\cos\\theta = ${tn(1 - Math.cos(theta), lang)}$.`;
    const parts = `$$K = ${tm(rowsOf(mat3.skew(n)), lang)}$$ $$n n^\\top = ${tm(rowsOf(mat3.outer(n)), lang)}$$`;
    return [
      trig,
      by(
        lang,
        `From the components of $n$: ${parts}($K^2 = n n^\\top - I$, not $n n^\\top$: the slide “Axe Angle en Matrice”, then the summary, write one for the other.)`,
        `À partir des composantes de $n$ : ${parts}($K^2 = n n^\\top - I$, et non $n n^\\top$ : la diapositive « Axe Angle en Matrice », puis le résumé, écrivent l’une pour l’autre.)`,
      ),
      `$$\\begin{aligned} R &= \\cos\\theta\\, I + \\sin\\theta\\, K + (1 - \\cos\\theta)\\, n n^\\top \\\\ &= ${tmFlat(answerOf('axis-angle-to-matrix', p), lang)} \\end{aligned}$$`,
    ];
  },
  concept: (p) => ({
    page: 'axis-angle',
    query: { axis: urlNumbers(p.axis as number[]), angle: urlNumbers([p.angleDeg as number]) },
  }),
};

const quatRotateVector: ExerciseText = {
  title: { en: 'Turning a vector with a quaternion', fr: 'Faire tourner un vecteur par un quaternion' },
  statement: (p, lang) => {
    const q = p.q as number[],
      unit = Math.abs(quat.norm(q as unknown as Quat) - 1) < 1e-9;
    const v = `$v = ${tt(p.v as number[], lang)}$`,
      given = `$q = ${tt(q, lang)}$`;
    const form = by(
      lang,
      "Give $v'$ as $(v'_x,\\ v'_y,\\ v'_z)$.",
      "Donnez $v'$ sous la forme $(v'_x ;\\ v'_y ;\\ v'_z)$.",
    );
    if (unit) {
      return by(
        lang,
        `Turn the vector ${v} by the unit quaternion ${given}, written ${quatForm(lang)}: compute $v'$, where $q_{v'} = q\\, q_v\\, q^*$. ${form}`,
        `Faites tourner le vecteur ${v} par le quaternion unitaire ${given}, écrit ${quatForm(lang)} : calculez $v'$, où $q_{v'} = q\\, q_v\\, q^*$. ${form}`,
      );
    }
    return by(
      lang,
      `Turn the vector ${v} by the rotation of the quaternion ${given}, written ${quatForm(lang)}. Careful: $q$ is not unit; it stands for the rotation of $q / \\|q\\|$. ${form}`,
      `Faites tourner le vecteur ${v} par la rotation du quaternion ${given}, écrit ${quatForm(lang)}. Attention : $q$ n’est pas unitaire ; il représente la rotation de $q / \\|q\\|$. ${form}`,
    );
  },
  hints: (_p, lang) => [
    by(
      lang,
      'The correspondence with rotations holds for unit quaternions only: check $\\|q\\|$ first.',
      'La correspondance avec les rotations ne vaut que pour les quaternions unitaires : vérifiez d’abord $\\|q\\|$.',
    ),
    by(
      lang,
      'Write $q = (s, w)$ with $s = (x, y, z)$: the lecture expands $q\\,(v, 0)\\,q^* = \\big((w^2 - s \\cdot s)\\, v + 2 (s \\cdot v)\\, s + 2 w\\, (s \\times v),\\ 0\\big)$.',
      'Écrivez $q = (s, w)$ avec $s = (x, y, z)$ : le cours développe $q\\,(v, 0)\\,q^* = \\big((w^2 - s \\cdot s)\\, v + 2 (s \\cdot v)\\, s + 2 w\\, (s \\times v),\\ 0\\big)$.',
    ),
    by(
      lang,
      'Compute $s \\cdot v$ and $s \\times v$ first. The order of the product matters: $q^*\\, q_v\\, q$ turns by the inverse rotation.',
      'Calculez d’abord $s \\cdot v$ et $s \\times v$. L’ordre du produit compte : $q^*\\, q_v\\, q$ fait tourner par la rotation inverse.',
    ),
  ],
  solution: (p, lang) => {
    const q = p.q as number[],
      v = p.v as Vec3,
      u = unitOf(q),
      length2 = q.reduce((sum, x) => sum + x * x, 0);
    const s: Vec3 = [u[0], u[1], u[2]],
      w = u[3],
      dot = vec3.dot(s, v),
      cross = vec3.cross(s, v),
      scalar = w * w - vec3.dot(s, s);
    const steps: string[] = [];
    if (Math.abs(length2 - 1) > 1e-9) {
      const norm = `$\\|q\\| = \\sqrt{${tn(length2, lang)}} = ${tn(Math.sqrt(length2), lang)}$`,
        unitTex = `$\\hat q = q / \\|q\\| = ${tt(u, lang)}$`;
      steps.push(
        by(
          lang,
          `${norm}: normalize first, ${unitTex}. (With $q$ itself, $q\\, q_v\\, q^*$ would be $\\|q\\|^2 = ${tn(length2, lang)}$ times $v'$.) Below, $s$ and $w$ are those of $\\hat q$.`,
          `${norm} : on normalise d’abord, ${unitTex}. (Avec $q$ lui-même, $q\\, q_v\\, q^*$ vaudrait $\\|q\\|^2 = ${tn(length2, lang)}$ fois $v'$.) Dans la suite, $s$ et $w$ sont ceux de $\\hat q$.`,
        ),
      );
    }
    steps.push(
      `$s = ${tt(s, lang)}$, $w = ${tn(w, lang)}$${by(lang, ';', ' ;')} $s \\cdot v = ${tn(dot, lang)}$, $s \\times v = ${tt(cross, lang)}$, $w^2 - s \\cdot s = ${tn(scalar, lang)}$.`,
    );
    const terms = `$(w^2 - s \\cdot s)\\, v = ${tt(vec3.scale(v, scalar), lang)}$, $2 (s \\cdot v)\\, s = ${tt(vec3.scale(s, 2 * dot), lang)}$, $2 w\\, (s \\times v) = ${tt(vec3.scale(cross, 2 * w), lang)}$.`;
    steps.push(
      by(
        lang,
        `The three terms of the lecture’s formula: ${terms}`,
        `Les trois termes de la formule du cours : ${terms}`,
      ),
    );
    steps.push(by(lang, 'Their sum:', 'Leur somme :') + ` $$v' = ${tt(answerOf('quat-rotate-vector', p), lang)}$$`);
    return steps;
  },
  concept: (p) => ({ page: 'quaternions', query: { q1: urlNumbers(p.q as number[]), v: urlNumbers(p.v as number[]) } }),
};

const quatToMatrix: ExerciseText = {
  title: { en: 'A unit quaternion to its matrix', fr: 'Du quaternion unitaire à sa matrice' },
  statement: (p, lang) =>
    by(
      lang,
      `Compute the rotation matrix $R$ of the unit quaternion $q = ${tt(p.q as number[], lang)}$, written ${quatForm(lang)}. ${askRows(lang)}`,
      `Calculez la matrice de rotation $R$ du quaternion unitaire $q = ${tt(p.q as number[], lang)}$, écrit ${quatForm(lang)}. ${askRows(lang)}`,
    ),
  hints: (_p, lang) => [
    by(
      lang,
      'Check $\\|q\\| = 1$: the lecture’s matrix holds for unit quaternions only.',
      'Vérifiez que $\\|q\\| = 1$ : la matrice du cours ne vaut que pour les quaternions unitaires.',
    ),
    by(
      lang,
      'Compute first the nine products $x^2, y^2, z^2$, $xy, xz, yz$, $wx, wy, wz$.',
      'Calculez d’abord les neuf produits $x^2, y^2, z^2$, $xy, xz, yz$, $wx, wy, wz$.',
    ),
    by(
      lang,
      'Diagonal: $1 - 2(y^2 + z^2)$, … Above it: $2(xy - wz)$, $2(xz + wy)$, $2(yz - wx)$; below it, the same with the signs of the $w$ terms flipped. Flipping them everywhere gives $R^\\top$, the inverse rotation.',
      'Diagonale : $1 - 2(y^2 + z^2)$, … Au-dessus : $2(xy - wz)$, $2(xz + wy)$, $2(yz - wx)$ ; en dessous, les mêmes avec le signe des termes en $w$ changé. Les changer partout donne $R^\\top$, la rotation inverse.',
    ),
  ],
  solution: (p, lang) => {
    const [x, y, z, w] = p.q as [number, number, number, number];
    const products = (
      [
        ['x^2', x * x],
        ['y^2', y * y],
        ['z^2', z * z],
        ['xy', x * y],
        ['xz', x * z],
        ['yz', y * z],
        ['wx', w * x],
        ['wy', w * y],
        ['wz', w * z],
      ] as const
    )
      .map(([name, value]) => `$${name} = ${tn(value, lang)}$`)
      .join(', ');
    const pair = (a: number, b: number) => `${tn(a, lang)}${sep(lang)}${tn(b, lang)}`;
    // entry by entry, as the lecture's matrix has them: the diagonal, then each pair above and below it
    const entries = [
      `R_{11} &= 1 - 2(y^2 + z^2) = ${tn(1 - 2 * (y * y + z * z), lang)}`,
      `R_{22} &= 1 - 2(x^2 + z^2) = ${tn(1 - 2 * (x * x + z * z), lang)}`,
      `R_{33} &= 1 - 2(x^2 + y^2) = ${tn(1 - 2 * (x * x + y * y), lang)}`,
      `R_{12},\\ R_{21} &= 2(xy \\mp wz) = ${pair(2 * (x * y - w * z), 2 * (x * y + w * z))}`,
      `R_{13},\\ R_{31} &= 2(xz \\pm wy) = ${pair(2 * (x * z + w * y), 2 * (x * z - w * y))}`,
      `R_{23},\\ R_{32} &= 2(yz \\mp wx) = ${pair(2 * (y * z - w * x), 2 * (y * z + w * x))}`,
    ];
    const formula = `$$\\begin{aligned} ${entries.join(' \\\\ ')} \\end{aligned}$$`;
    return [
      by(lang, `The products: ${products}.`, `Les produits : ${products}.`),
      by(
        lang,
        `Into the lecture’s matrix, entry by entry: ${formula}`,
        `Dans la matrice du cours, coefficient par coefficient : ${formula}`,
      ),
      `$$R = ${tmFlat(answerOf('quat-to-matrix', p), lang)}$$`,
    ];
  },
  concept: (p) => ({ page: 'quaternions', query: { q1: urlNumbers(p.q as number[]) } }),
};

const nlerp: ExerciseText = {
  title: { en: 'LERP between two quaternions, normalized', fr: 'Interpolation LERP normalisée' },
  statement: (p, lang) => {
    const given = `$q_1 = ${tt(p.q1 as number[], lang)}$`,
      other = `$q_2 = ${tt(p.q2 as number[], lang)}$`,
      t = `$t = ${tn(p.t as number, lang)}$`;
    const formula = '$$q(t) = \\frac{(1 - t)\\, q_1 + t\\, q_2}{\\|(1 - t)\\, q_1 + t\\, q_2\\|}$$';
    return by(
      lang,
      `Interpolate between the unit quaternions ${given} and ${other}, written ${quatForm(lang)}, at ${t}, with the lecture’s LERP, normalized, along the shortest path: ${formula} Give $q(t)$ as ${quatForm(lang)}.`,
      `Interpolez entre les quaternions unitaires ${given} et ${other}, écrits ${quatForm(lang)}, en ${t}, par la LERP du cours, normalisée, par le plus court chemin : ${formula} Donnez $q(t)$ sous la forme ${quatForm(lang)}.`,
    );
  },
  hints: (_p, lang) => [
    by(
      lang,
      '$q_2$ and $-q_2$ are the same rotation, but not the same path in the 4D space of quaternions: look at the sign of $q_1 \\cdot q_2$ first.',
      '$q_2$ et $-q_2$ représentent la même rotation, mais pas le même chemin dans l’espace 4D des quaternions : regardez d’abord le signe de $q_1 \\cdot q_2$.',
    ),
    by(
      lang,
      'The lecture’s rule (stated for SLERP, the same for LERP): if $q_1 \\cdot q_2 < 0$, replace $q_2$ by $-q_2$; the path $q_1 \\to -q_2$ is then the shorter one.',
      'La règle du cours (énoncée pour SLERP, la même pour LERP) : si $q_1 \\cdot q_2 < 0$, remplacez $q_2$ par $-q_2$ ; le chemin $q_1 \\to -q_2$ est alors le plus court.',
    ),
    by(
      lang,
      'Weight $q_1$ by $1 - t$ and $q_2$ by $t$, then divide by the norm: without it the result is not a unit quaternion.',
      'Pondérez $q_1$ par $1 - t$ et $q_2$ par $t$, puis divisez par la norme : sans elle, le résultat n’est pas un quaternion unitaire.',
    ),
  ],
  solution: (p, lang) => {
    const q1 = p.q1 as Quat,
      q2 = p.q2 as Quat,
      t = p.t as number,
      d = quat.dot(q1, q2),
      near = nearSide(q1, q2);
    const combination = lerp4(q1, near, t),
      length = Math.hypot(...combination);
    const dotTex = (relation: string) => `$q_1 \\cdot q_2 = ${tn(d, lang)} ${relation}$`;
    const side =
      d < 0
        ? by(
            lang,
            `${dotTex('< 0')}: take $-q_2 = ${tt(near, lang)}$ instead (the lecture: the path $q_1 \\to -q_2$ is then the shorter one).`,
            `${dotTex('< 0')} : on prend $-q_2 = ${tt(near, lang)}$ à la place (le cours : le chemin $q_1 \\to -q_2$ est alors le plus court).`,
          )
        : by(
            lang,
            `${dotTex('\\geq 0')}: keep $q_2$, the path $q_1 \\to q_2$ is already the shorter one.`,
            `${dotTex('\\geq 0')} : on garde $q_2$, le chemin $q_1 \\to q_2$ est déjà le plus court.`,
          );
    const weights = `$1 - t = ${tn(1 - t, lang)}$`;
    return [
      side,
      by(
        lang,
        `With ${weights}, the combination $(1 - t)\\, q_1 + t\\, q_2$ is $$${tt(combination, lang)}$$`,
        `Avec ${weights}, la combinaison $(1 - t)\\, q_1 + t\\, q_2$ vaut $$${tt(combination, lang)}$$`,
      ),
      by(
        lang,
        `Its norm is $${tn(length, lang)}$ (less than 1: the straight segment cuts inside the 4D sphere; the lecture notes that LERP’s angular speed is not constant). Divided by it: $$q(t) = ${tt(answerOf('nlerp', p), lang)}$$`,
        `Sa norme vaut $${tn(length, lang)}$ (moins de 1 : le segment passe à l’intérieur de la sphère 4D ; le cours note que la vitesse angulaire de la LERP n’est pas constante). On divise par elle : $$q(t) = ${tt(answerOf('nlerp', p), lang)}$$`,
      ),
    ];
  },
  concept: (p) => {
    const angles = (q: Quat) => urlNumbers(euler.fromQuat(q, 'XYZ').map((x) => x / DEG));
    return {
      page: 'interpolation',
      query: {
        conv: 'XYZ',
        from: angles(p.q1 as Quat),
        to: angles(p.q2 as Quat),
        t: urlNumbers([p.t as number]),
        shortest: '1',
      },
    };
  },
};

export const MORE_ROTATIONS_TEXTS: Readonly<Record<string, ExerciseText>> = {
  'euler-to-matrix': eulerToMatrix,
  'matrix-to-euler-at-lock': matrixToEulerAtLock,
  'axis-angle-to-matrix': axisAngleToMatrix,
  'quat-rotate-vector': quatRotateVector,
  'quat-to-matrix': quatToMatrix,
  nlerp,
};
