/** One sentence per verdict, in both languages (the engine has no DOM and no i18n module). */
import type { AnswerKind, Lang, Mistake } from './types';

type Key = Mistake | 'wrong' | 'zero-axis';

const MESSAGES: Record<Lang, Record<Key, string>> = {
  en: {
    wrong: 'Not the right answer: compare your numbers with the statement step by step, or open a hint.',
    transposed: 'This is the transpose of the right matrix (or of its rotation block): rows and columns swapped.',
    'reversed-order':
      'The factors are multiplied the other way round: the product does not commute, and the right one acts first.',
    'degrees-radians': 'Degrees and radians mixed up: the angle was used or given in the other unit.',
    passive: 'This is the inverse rotation (Rᵀ, q*): the passive form, which turns the frame instead of the object.',
    'not-normalized': 'The direction is right but not the length: a unit value is asked, divide by its norm.',
    'long-path':
      'This goes the long way round, through the far side of q2: of q2 and −q2 (the same rotation), interpolate towards the one nearer to q1, −q2 when q1 · q2 < 0.',
    'not-inverse-transpose':
      'Normals take N = (M⁻¹)ᵀ: not M, not M⁻¹, not Mᵀ (only for a rotation are they all alike).',
    'translation-sign': 'The linear part is right but not the translation: check its sign and which side R acts on.',
    malformed: 'The answer does not have the expected shape, or a number is not finite.',
    'sphere-only': 'Past d = 1/√2 the lecture’s ArcBall leaves the sphere for the hyperbola z = 1/(2d).',
    'slide-k-squared':
      'K² = n nᵀ − I, not n nᵀ: the slide “Axe Angle en Matrice” labels n nᵀ as K² under its brace, and the summary repeats it (their full matrices are right). Use cos θ I + sin θ K + (1 − cos θ) n nᵀ, or I + sin θ K + (1 − cos θ) K², the same matrix.',
    'slide-euler-matrices':
      'This is the product of the matrices printed on the lecture’s first slide on Euler angles, where R_x and R_z are transposed (their passive form; R_y is right). Take the active R_x, R_y, R_z, as the gimbal-lock slide does.',
    'scalar-first':
      'These are the right numbers in the order (w, x, y, z): the lecture and three.js write the real part last, q = (x, y, z, w).',
    'swapped-t': 't and 1 − t are swapped: at t = 0 the interpolation is at q1, at t = 1 at q2.',
    cofactor:
      'This is det M · (M⁻¹)ᵀ, the cofactor matrix: the right directions for normals (they are renormalized anyway), but (M⁻¹)ᵀ itself was asked: divide by det M.',
    'half-angle': 'This is half the angle: a unit quaternion’s w is cos(θ/2), so θ = 2 arccos |q1 · q2|.',
    'zero-axis': 'The axis has zero length: a rotation needs a direction.',
    'scale-not-inverted':
      'The scale is not inverted: M⁻¹ undoes the scale s with 1/s, in the linear part and in the translation.',
    'translation-not-scaled':
      'The linear part is right, but the translation lacks its 1/s: M⁻¹ = [(1/s) Rᵀ, −(1/s) Rᵀ t; 0 1], the scale is undone on t too (−Rᵀ t forgets it).',
    nlerp:
      'This is NLERP (the normalized LERP), not SLERP: the two agree only at t = 0, ½ and 1. In between, SLERP turns by t times the whole angle and NLERP does not: q(t) = sin((1 − t)Ω)/sin Ω q1 + sin(tΩ)/sin Ω q2, with cos Ω = q1 · q2.',
  },
  fr: {
    wrong: 'Ce n’est pas la bonne réponse : reprenez l’énoncé pas à pas, ou ouvrez un indice.',
    transposed: 'C’est la transposée de la bonne matrice (ou de son bloc de rotation) : lignes et colonnes échangées.',
    'reversed-order':
      'Les facteurs sont multipliés dans l’autre ordre : le produit ne commute pas, et c’est celui de droite qui agit d’abord.',
    'degrees-radians': 'Degrés et radians confondus : l’angle a été pris ou donné dans l’autre unité.',
    passive: 'C’est la rotation inverse (Rᵀ, q*) : la forme passive, qui fait tourner le repère au lieu de l’objet.',
    'not-normalized':
      'La direction est bonne, pas la longueur : une valeur unitaire est demandée, divisez par sa norme.',
    'long-path':
      'Ce chemin fait le grand tour, par le côté opposé de q2 : de q2 et −q2 (la même rotation), interpolez vers celui qui est le plus proche de q1, −q2 si q1 · q2 < 0.',
    'not-inverse-transpose':
      'Les normales se transforment par N = (M⁻¹)ᵀ : ni M, ni M⁻¹, ni Mᵀ (elles ne coïncident que pour une rotation).',
    'translation-sign': 'La partie linéaire est juste, pas la translation : vérifiez son signe et de quel côté R agit.',
    malformed: 'La réponse n’a pas la forme attendue, ou un nombre n’est pas fini.',
    'sphere-only': 'Au-delà de d = 1/√2, l’ArcBall du cours quitte la sphère pour l’hyperbole z = 1/(2d).',
    'slide-k-squared':
      'K² = n nᵀ − I, et non n nᵀ : la diapositive « Axe Angle en Matrice » nomme n nᵀ « K² » sous son accolade, et le résumé le reprend (leurs matrices développées, elles, sont justes). Prenez cos θ I + sin θ K + (1 − cos θ) n nᵀ, ou I + sin θ K + (1 − cos θ) K², qui est la même matrice.',
    'slide-euler-matrices':
      'C’est le produit des matrices imprimées sur la première diapositive du cours sur les angles d’Euler, où R_x et R_z sont transposées (leur forme passive ; R_y est juste). Prenez les formes actives de R_x, R_y, R_z, comme la diapositive du gimbal lock.',
    'scalar-first':
      'Ce sont les bons nombres, mais dans l’ordre (w ; x ; y ; z) : le cours et three.js écrivent la partie réelle en dernier, q = (x ; y ; z ; w).',
    'swapped-t': 't et 1 − t sont échangés : à t = 0 l’interpolation est en q1, à t = 1 en q2.',
    cofactor:
      'C’est det M · (M⁻¹)ᵀ, la matrice des cofacteurs : les bonnes directions pour les normales (renormalisées de toute façon), mais c’est (M⁻¹)ᵀ elle-même qui est demandée : divisez par det M.',
    'half-angle':
      'C’est la moitié de l’angle : le w d’un quaternion unitaire vaut cos(θ/2), donc θ = 2 arccos |q1 · q2|.',
    'zero-axis': 'L’axe est de longueur nulle : une rotation a besoin d’une direction.',
    'scale-not-inverted':
      'L’échelle n’est pas inversée : M⁻¹ défait le facteur s par 1/s, dans la partie linéaire comme dans la translation.',
    'translation-not-scaled':
      'La partie linéaire est juste, mais il manque le 1/s dans la translation : M⁻¹ = [(1/s) Rᵀ, −(1/s) Rᵀ t ; 0 1], l’échelle est défaite sur t aussi (−Rᵀ t l’oublie).',
    nlerp:
      'C’est la NLERP (la LERP normalisée), pas la SLERP : elles ne coïncident qu’en t = 0, ½ et 1. Entre les deux, la SLERP tourne de t fois l’angle total, la NLERP non : q(t) = sin((1 − t)Ω)/sin Ω q1 + sin(tΩ)/sin Ω q2, avec cos Ω = q1 · q2.',
  },
};

export function message(key: Key, lang: Lang): string {
  return MESSAGES[lang][key];
}

/** How each kind is compared, as `check` applies it (TOLERANCE in answers.ts): the page shows it under the fields. */
const TOLERANCE_NOTES: Record<Lang, Record<AnswerKind, string>> = {
  en: {
    number: 'Checked to within 10⁻³ on the number: 4 decimals are enough.',
    vec3: 'Checked to within 10⁻³ on each number: 4 decimals are enough.',
    mat3: 'Checked to within 10⁻³ on each entry: 4 decimals are enough.',
    mat4: 'Checked to within 10⁻³ on each entry: 4 decimals are enough.',
    quat: 'Checked to within 10⁻³ on each component, q or −q (the same rotation): 4 decimals are enough.',
    euler:
      'Checked by the rotation the angles give: its quaternion to within 10⁻³ on each component (about 0.1° on an angle); every triple of that rotation passes.',
    axisAngle:
      'Checked by the rotation it gives: its quaternion to within 10⁻³ on each component (about 0.1° on the angle); (−n, −θ) and θ + 360° pass too, and the axis must be unit to within 10⁻³.',
    expression:
      'Checked by evaluating it at several random values of the symbols: each entry to within 10⁻³ of the right matrix.',
  },
  fr: {
    number: 'Vérifié à 10⁻³ près : 4 décimales suffisent.',
    vec3: 'Chaque nombre est vérifié à 10⁻³ près : 4 décimales suffisent.',
    mat3: 'Chaque coefficient est vérifié à 10⁻³ près : 4 décimales suffisent.',
    mat4: 'Chaque coefficient est vérifié à 10⁻³ près : 4 décimales suffisent.',
    quat: 'Chaque composante est vérifiée à 10⁻³ près, pour q ou −q (la même rotation) : 4 décimales suffisent.',
    euler:
      'Vérifié par la rotation que donnent les angles : son quaternion à 10⁻³ près sur chaque composante (environ 0,1° sur un angle) ; tout triplet de cette rotation est accepté.',
    axisAngle:
      'Vérifié par la rotation obtenue : son quaternion à 10⁻³ près sur chaque composante (environ 0,1° sur l’angle) ; (−n ; −θ) et θ + 360° sont acceptés aussi, et l’axe doit être unitaire à 10⁻³ près.',
    expression:
      'Vérifiée en l’évaluant pour plusieurs valeurs des symboles tirées au hasard : chaque coefficient à 10⁻³ près de la bonne matrice.',
  },
};

/** The sentence under an answer field of this kind: how it is checked, and to what tolerance. */
export function toleranceNote(kind: AnswerKind, lang: Lang): string {
  return TOLERANCE_NOTES[lang][kind];
}

/** The verdict of a right answer, with the tolerance it was checked to. */
export function correctMessage(kind: AnswerKind, lang: Lang): string {
  return `${lang === 'fr' ? 'Juste.' : 'Correct.'} ${toleranceNote(kind, lang)}`;
}

/** "a, b and c" (EN) or "a, b et c" (FR). */
function joined(items: readonly string[], lang: Lang): string {
  if (items.length <= 1) return items.join('');
  return `${items.slice(0, -1).join(', ')} ${lang === 'fr' ? 'et' : 'and'} ${items.at(-1)!}`;
}

/** The names of a non-matrix answer's entries, in the order of `partialCredit`'s indices. */
const ENTRY_NAMES: Partial<Record<AnswerKind, readonly string[]>> = {
  vec3: ['x', 'y', 'z'],
  quat: ['x', 'y', 'z', 'w'],
  euler: ['α', 'β', 'γ'],
  axisAngle: ['nₓ', 'n_y', 'n_z', 'θ'],
};

/**
 * Which entries are off, in words: by row for a matrix ("Row 2: entries 1 and 3 are off."), by name for the other
 * kinds ("Off: x and w."); `off` as `partialCredit` gives it (row-major indices).
 */
export function offMessage(kind: AnswerKind, off: readonly number[], lang: Lang): string {
  const fr = lang === 'fr';
  const size = kind === 'mat3' ? 3 : kind === 'mat4' ? 4 : 0;
  if (off.length > 1 && off.length === (size > 0 ? size * size : ENTRY_NAMES[kind]?.length))
    return fr ? (size > 0 ? 'Tous les coefficients sont faux.' : 'Tout est faux.') : 'Every entry is off.';
  if (size > 0) {
    const byRow = new Map<number, number[]>();
    for (const k of off)
      byRow.set(Math.floor(k / size) + 1, [...(byRow.get(Math.floor(k / size) + 1) ?? []), (k % size) + 1]);
    const parts = [...byRow].map(([row, cols]) => {
      const many = cols.length > 1;
      if (cols.length === size)
        return fr ? `ligne ${row} : tous les coefficients faux` : `row ${row}: every entry is off`;
      const list = joined(cols.map(String), lang);
      return fr
        ? `ligne ${row} : ${many ? 'coefficients' : 'coefficient'} ${list} faux`
        : `row ${row}: ${many ? 'entries' : 'entry'} ${list} ${many ? 'are' : 'is'} off`;
    });
    const text = parts.join(fr ? ' ; ' : '; ');
    return `${text.charAt(0).toUpperCase()}${text.slice(1)}.`;
  }
  const names = ENTRY_NAMES[kind];
  const list = names
    ? joined(
        off.map((k) => names[k]!),
        lang,
      )
    : fr
      ? 'la réponse'
      : 'the answer';
  return fr ? `Faux : ${list}.` : `Off: ${list}.`;
}
