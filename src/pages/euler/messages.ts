/** The Euler page's own strings, bundled with this page only (the site's shared ones are in src/i18n). */
import type { PageCatalog } from '../../i18n';

const en = {
  'euler.ringsIntrinsic':
    'Rings from outside in: {rings}. Intrinsic: R = {product}, so the outer ring is the first rotation (α) and carries the others.',
  'euler.ringsExtrinsic':
    'Rings from outside in: {rings}. Extrinsic: R = {product}, so the outer ring is the last rotation (γ), about a fixed axis; the first one (α) is the inner ring.',
  'euler.lockNow':
    'Gimbal lock: the outer and inner rings (highlighted) turn about the same line. Only {what} matters: one degree of freedom is lost.',
  'euler.lockDistance': 'The middle angle is {distance} from gimbal lock.',
  'euler.rank': 'Map (α, β, γ) → rotation: rank {rank}; singular values {sigma}.',
  'euler.rankSingular': 'Map (α, β, γ) → rotation: rank {rank}; singular values {sigma}: numerically singular.',
  'euler.lockButton': 'Go to gimbal lock',
  'euler.lecture': 'The lecture’s example, in your convention',
  'euler.lectureIntro':
    'At the lock nearest to your angles ({middle}), with your α and γ: the inner rotation slides through the middle one onto the outer axis.',
  'euler.lectureCheck': 'The closed form and the three matrices multiplied out differ by at most {error}.',
  'euler.lectureSum': 'Only {what} = {value} matters: raising α and lowering γ by the same amount changes nothing.',
  'euler.lectureDifference': 'Only {what} = {value} matters: raising α and γ by the same amount changes nothing.',
  'euler.lectureIsSlide': 'This is the lecture’s own example, Rx(α) Ry(π/2) Rz(γ), as on its slide.',
  'euler.lectureSlide': 'The lecture’s slide shows the same for XYZ at β = π/2:',
  'euler.lecturePassive':
    'The lecture’s first slide on Euler angles prints Rx and Rz transposed — the passive form, which turns the axes rather than the object — beside an active Ry, so their product is neither form. Its gimbal-lock slide, like this site and three.js, uses the active form: its matrices are the ones here.',
  'euler.factors': 'Three rotations, three matrices',
  'euler.factorsIntro':
    'Three rotations in a row about fixed orthogonal axes: in {conv}, R = {product}, each factor a matrix at your angle ({angles}).',
  'euler.factorsCheck': 'The three matrices multiplied out give R to within {error}.',
  'euler.try': 'Try the lost axis',
  'euler.tryIntro':
    'Ask for a small {deg} turn about n = {axis} (the black arrow n), the direction the angles control least.',
  'euler.tryIntroLocked':
    'Ask for a small {deg} turn about n = {axis} (the black arrow n). At the lock the three pivots lie in one plane, that of the outer and middle rings, and n is perpendicular to it: no ring turns about n.',
  'euler.tryRates':
    'To first order the angles must change at the rates dα/dθ = {a}, dβ/dθ = {b}, dγ/dθ = {c} per unit of turn θ about n (° per °, or rad per rad): they grow like 1/σ_min = {inverse}.',
  'euler.tryRatesNone':
    'To first order no change of α, β, γ turns about n: σ_min = {sigma}, so the rates would be infinite (1/σ_min).',
  'euler.tryExact':
    'Exactly, the orientation turned {deg} about n has the angles {angles}: the angle that moves most jumps by {jump}.',
  'euler.tryApply': 'Apply this turn',
  'euler.tryLocked': 'The turn is reached, but not by a small change: the rings must flip (the “gimbal flip”).',
  'euler.tryNear':
    'Near the lock a small turn about n needs a large jump of the angles (the “gimbal flip”): the first-order rates hold only for turns much smaller than the distance to the lock.',
  'euler.tryFree':
    'Away from the lock, small changes of the angles give any small turn: {deg} × the rates is close to the exact change.',
  'euler.paths': 'Euler path or shortest path',
  'euler.to': 'Other orientation (α, β, γ)',
  'euler.toSameAngle': '{name} = {typed} is the same angle as {shown}',
  'euler.toSameAngles': '{changes}: the Euler path interpolates the angles as typed, from {from} to {to}.',
  'euler.toSameOrientation':
    '{typed} is the same orientation as {shown} (β within {min} to {max}, as on its slider): the Euler path interpolates the angles as typed, from {from} to {typed}.',
  'euler.pathEuler':
    'Interpolating the three angles (dashed): the object turns {turn} in all; the grey point at the end of the rod travels {length}.',
  'euler.pathSlerp': 'Shortest path, slerp (solid): {turn}; the grey point travels {length}.',
  'euler.play': 'Play both paths',
  'euler.at':
    'At t = {t}, the turn in all so far (the length of the path, not the angle from the start): {euler} interpolating the angles, {slerp} by slerp; the two orientations are {apart} apart: the thin orange and blue frames on the object, and the dots on the paths.',
  'euler.describe': 'three gimbal rings, convention {conv}, angles {angles}{lock}',
  'euler.lockedShort': ', in gimbal lock',
} as const;

const fr: Record<keyof typeof en, string> = {
  'euler.ringsIntrinsic':
    'Anneaux de l’extérieur vers l’intérieur : {rings}. Intrinsèque : R = {product}, l’anneau extérieur est donc la première rotation (α) et entraîne les autres.',
  'euler.ringsExtrinsic':
    'Anneaux de l’extérieur vers l’intérieur : {rings}. Extrinsèque : R = {product}, l’anneau extérieur est donc la dernière rotation (γ), autour d’un axe fixe ; la première (α) est l’anneau intérieur.',
  'euler.lockNow':
    'Blocage de cardan : les anneaux extérieur et intérieur (en surbrillance) tournent autour de la même droite. Seul {what} compte : un degré de liberté est perdu.',
  'euler.lockDistance': 'L’angle intermédiaire est à {distance} du blocage de cardan.',
  'euler.rank': 'Application (α, β, γ) → rotation : rang {rank} ; valeurs singulières {sigma}.',
  'euler.rankSingular':
    'Application (α, β, γ) → rotation : rang {rank} ; valeurs singulières {sigma} : numériquement singulière.',
  'euler.lockButton': 'Aller au blocage de cardan',
  'euler.lecture': 'L’exemple du cours, dans votre convention',
  'euler.lectureIntro':
    'Au blocage le plus proche de vos angles ({middle}), avec vos α et γ : à travers la rotation intermédiaire, la rotation intérieure se reporte sur l’axe extérieur.',
  'euler.lectureCheck': 'L’expression explicite et le produit des trois matrices diffèrent d’au plus {error}.',
  'euler.lectureSum': 'Seul {what} = {value} compte : augmenter α et diminuer γ d’autant ne change rien.',
  'euler.lectureDifference': 'Seul {what} = {value} compte : augmenter α et γ d’autant ne change rien.',
  'euler.lectureIsSlide': 'C’est l’exemple même du cours, Rx(α) Ry(π/2) Rz(γ), tel que sur la diapositive.',
  'euler.lectureSlide': 'La diapositive du cours montre la même chose pour XYZ à β = π/2 :',
  'euler.lecturePassive':
    'La première diapositive du cours sur les angles d’Euler écrit Rx et Rz transposées — la forme passive, qui fait tourner les axes et non l’objet — à côté d’une Ry active : leur produit n’est ni l’une ni l’autre forme. La diapositive du blocage de cardan, comme ce site et three.js, utilise la forme active : ses matrices sont celles d’ici.',
  'euler.factors': 'Trois rotations, trois matrices',
  'euler.factorsIntro':
    'Trois rotations consécutives autour d’axes fixes orthogonaux : en {conv}, R = {product}, chaque facteur étant une matrice à votre angle ({angles}).',
  'euler.factorsCheck': 'Le produit des trois matrices donne R à {error} près.',
  'euler.try': 'Essayer l’axe perdu',
  'euler.tryIntro':
    'Demandons une petite rotation de {deg} autour de n = {axis} (la flèche noire n), la direction que les angles contrôlent le moins.',
  'euler.tryIntroLocked':
    'Demandons une petite rotation de {deg} autour de n = {axis} (la flèche noire n). Au blocage, les trois pivots sont dans un même plan, celui des anneaux extérieur et intermédiaire, et n lui est perpendiculaire : aucun anneau ne tourne autour de n.',
  'euler.tryRates':
    'Au premier ordre, les angles devraient varier à raison de dα/dθ = {a} ; dβ/dθ = {b} ; dγ/dθ = {c} par unité de rotation θ autour de n (en ° par °, ou en rad par rad) : ces taux croissent comme 1/σ_min = {inverse}.',
  'euler.tryRatesNone':
    'Au premier ordre, aucune variation de α, β, γ ne fait tourner autour de n : σ_min = {sigma}, les taux seraient infinis (1/σ_min).',
  'euler.tryExact':
    'Exactement : l’orientation obtenue en tournant de {deg} autour de n a pour angles {angles} ; l’angle qui varie le plus saute de {jump}.',
  'euler.tryApply': 'Appliquer cette rotation',
  'euler.tryLocked':
    'La rotation est atteinte, mais pas par un petit changement : les anneaux doivent basculer d’un coup (le « gimbal flip », comme on dit en anglais).',
  'euler.tryNear':
    'Près du blocage, une petite rotation autour de n exige un grand saut des angles (les anneaux basculent : le « gimbal flip ») : les taux du premier ordre ne valent que pour des rotations bien plus petites que la distance au blocage.',
  'euler.tryFree':
    'Loin du blocage, de petits changements des angles donnent n’importe quelle petite rotation : {deg} multipliés par ces taux donnent presque exactement le changement nécessaire.',
  'euler.paths': 'Chemin d’Euler ou plus court chemin',
  'euler.to': 'Autre orientation (α, β, γ)',
  'euler.toSameAngle': '{name} = {typed} est le même angle que {shown}',
  'euler.toSameAngles': '{changes} : le chemin d’Euler interpole les angles tels que saisis, de {from} à {to}.',
  'euler.toSameOrientation':
    '{typed} est la même orientation que {shown} (β entre {min} et {max}, comme sur son curseur) : le chemin d’Euler interpole les angles tels que saisis, de {from} à {typed}.',
  'euler.pathEuler':
    'En interpolant les trois angles (pointillés) : l’objet tourne de {turn} en tout ; le point gris au bout de la tige parcourt {length}.',
  'euler.pathSlerp': 'Plus court chemin, SLERP (trait plein) : {turn} ; le point gris parcourt {length}.',
  'euler.play': 'Lancer les deux chemins',
  'euler.at':
    'À t = {t}, la rotation totale parcourue jusqu’ici (la longueur du chemin, pas l’angle depuis le départ) : {euler} en interpolant les angles, {slerp} par SLERP ; les deux orientations sont à {apart} l’une de l’autre : les repères fins orange et bleu sur l’objet, et les points sur les chemins.',
  'euler.describe': 'trois anneaux de cardan, convention {conv}, angles {angles}{lock}',
  'euler.lockedShort': ', en blocage de cardan',
};

export const messages: PageCatalog = { en, fr };

// its keys join the site's MessageKey (src/i18n): every t(key) is type-checked
declare module '../../i18n' {
  interface PageMessages extends Record<keyof typeof en, string> {}
}
