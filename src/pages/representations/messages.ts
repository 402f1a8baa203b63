/** The representations page's own strings, bundled with this page only (the site's shared ones are in src/i18n). */
import type { PageCatalog } from '../../i18n';

const en = {
  'representations.intrinsic':
    'Intrinsic (upper case): each rotation turns about the axes as the previous ones moved them, so {name} means R = {product}.',
  'representations.extrinsic':
    'Extrinsic (lower case): each rotation turns about the fixed world axes, so {name} means R = {product} (the first angle acts first, on the right).',
  'representations.tait': 'Tait-Bryan (three different axes): gimbal lock when the middle angle is ±90°.',
  'representations.proper': 'Proper Euler (first axis = last axis): gimbal lock when the middle angle is 0° or 180°.',
  'representations.matrixInput': 'The matrix, row by row',
  'representations.matrixEdit': 'R, row by row (type or paste a matrix)',
  'representations.matrixTyped': 'M, as typed (not a rotation)',
  'representations.matrix': 'Rotation matrix R',
  'representations.matrixPassive': 'Passive matrix Rᵀ',
  'representations.matrixNearest': 'Nearest rotation R',
  'representations.matrixNearestPassive': 'Nearest rotation, passive: Rᵀ',
  'representations.axisAngle': 'Axis-angle (n, θ) and rotation vector θn',
  'representations.axis': 'Axis n (normalized for you)',
  'representations.rotationVector': 'Rotation vector θn (rad, as scipy’s rotvec)',
  'representations.otherWay':
    '{asked} about n is {canonical} about −n: the rotation vector and the quaternion use that form (θ ≤ 180°).',
  'representations.halfTurn':
    '{angle} about n and {angle} about −n are the same rotation (q and −q, both with w = 0). The rotation vector and the quaternion use {which} = {axis}, the canonical form: for a half turn, the axis whose first non-zero component is positive.',
  'representations.zeroAxis': 'The axis cannot be zero: it gives the direction of the rotation.',
  'representations.zeroQuat': 'The zero quaternion is no rotation: at least one component must be non-zero.',
  'representations.quaternion': 'Unit quaternion q',
  'representations.quatXyzw': 'q = (x, y, z, w)',
  'representations.quatWxyz': 'q = (w, x, y, z)',
  'representations.scalarFirst': 'Scalar first: (w, x, y, z)',
  'representations.scalarFirstNote':
    'w first is the order of scipy’s scalar_first=True and of Eigen’s Quaterniond(w, x, y, z); the lecture, three.js and gl-matrix put w last.',
  'representations.checks': 'Live checks',
  'representations.checkOrthogonality': '{m}ᵀ{m} = I — largest error {value}',
  'representations.checkDeterminant': 'det {m} = 1 — det {m} = {value}',
  'representations.checkNorm': '‖q‖ = 1 — ‖q‖ = {value}',
  'representations.checksTyped': 'M is the matrix as typed; q is that of its nearest rotation R, which the page uses.',
  'representations.notRotation': 'M is not a rotation: {reasons}.',
  'representations.failsOrthogonality': 'MᵀM differs from I by up to {value}',
  'representations.failsDeterminant': 'det M = {value} instead of 1',
  'representations.nearestStretch':
    'M is a rotation times a stretch: M = R D, with D symmetric positive definite (its eigenvalues are the stretches: {stretches}). The page turns by R, the nearest rotation to M.',
  'representations.nearestReflectionTie':
    'det M < 0: M is a reflection (it turns space inside out, like a mirror), which no rotation does. Its two smallest stretches are equal (eigenvalues of D {stretches}), so no rotation is the nearest: infinitely many are equally near (for the mirror diag(1, 1, −1): every rotation about an axis in the mirror’s plane, by any angle, the identity included). The page turns by one of them, an arbitrary choice.',
  'representations.nearestReflection':
    'det M < 0: M is a reflection (it turns space inside out, like a mirror), which no rotation does. Its nearest rotation is the R of the polar decomposition M = R D, with det R = +1; D is symmetric and holds the reflection: one negative eigenvalue (eigenvalues {stretches}). The page turns by R.',
  'representations.nearestFlat':
    'det M = 0: M flattens space onto a plane. It still has one nearest rotation: the R of the polar decomposition M = R D (D symmetric, eigenvalues {stretches}, one of them 0). The page turns by R.',
  'representations.nearestRank1':
    'M has rank 1 (its rows are parallel): it flattens space onto a line, and infinitely many rotations are equally near it. The page turns by one of them, an arbitrary choice.',
  'representations.nearestZero':
    'The zero matrix is equally far from every rotation: none is nearest. The page turns by one of them, an arbitrary choice.',
  'representations.tooLarge': '{sign}∞ for a double (past 10³⁰⁸)',
  'representations.tooSmall': '0 for a double, yet not 0 (below 10⁻³²³)',
  'representations.useNearest': 'Replace by the nearest rotation',
  'representations.nonUnit': '‖q‖ = {norm}: not a unit quaternion. The normalized q/‖q‖ is used: {normalized}.',
  'representations.passive': 'Passive view (turn the frame, not the vector)',
  'representations.activeNote':
    'Active: R turns vectors, v′ = R v; Rx(α) has the rows (1, 0, 0), (0, cos α, −sin α), (0, sin α, cos α).',
  'representations.passiveNote':
    'Passive: the same numbers turn the frame instead; the matrix shown is Rᵀ (the fields above hold {fields}). The lecture’s first Euler slide prints Rx and Rz in this passive (transposed) form, and Ry active: the passive form is the same rotation seen from the other side.',
  'representations.threeOrder': 'three.js Euler',
  'representations.threeSame': "new THREE.Euler({args}, '{order}') — same order as {name}.",
  'representations.threeReversed':
    "new THREE.Euler({args}, '{order}') — extrinsic {name} is intrinsic {order} with the angles in reverse order.",
  'representations.threeNone':
    'No three.js order: {name} is a proper Euler convention (first axis = last), and three.js only has Tait-Bryan orders. Use the quaternion: new THREE.Quaternion({quat}).',
  'representations.threeAnglesNote': 'three.js takes the angles per axis (x, y, z), whatever the order.',
  'representations.formula': 'From axis-angle to quaternion',
  'representations.gimbal': 'Gimbal lock: only {what} is determined; the split shown is one of infinitely many.',
  'representations.describe': 'an object turned by the rotation {summary}',
} as const;

const fr: Record<keyof typeof en, string> = {
  'representations.intrinsic':
    'Intrinsèque (majuscules) : chaque rotation se fait autour des axes tels que les rotations précédentes les ont déplacés ; {name} signifie donc R = {product}.',
  'representations.extrinsic':
    'Extrinsèque (minuscules) : chaque rotation se fait autour des axes fixes du monde ; {name} signifie donc R = {product} (le premier angle agit en premier, à droite).',
  'representations.tait':
    'Tait-Bryan (trois axes différents) : blocage de cardan quand l’angle intermédiaire vaut ±90°.',
  'representations.proper':
    'Euler propre (premier axe = dernier axe) : blocage de cardan quand l’angle intermédiaire vaut 0° ou 180°.',
  'representations.matrixInput': 'La matrice, ligne par ligne',
  'representations.matrixEdit': 'R ligne par ligne (saisir ou coller une matrice)',
  'representations.matrixTyped': 'M telle que saisie (pas une rotation)',
  'representations.matrix': 'Matrice de rotation R',
  'representations.matrixPassive': 'Matrice passive Rᵀ',
  'representations.matrixNearest': 'R, la rotation la plus proche',
  'representations.matrixNearestPassive': 'Rotation la plus proche, vue passive : Rᵀ',
  'representations.axisAngle': 'Axe-angle (n, θ) et vecteur rotation θn',
  'representations.axis': 'Axe n (normalisé pour vous)',
  'representations.rotationVector': 'Vecteur rotation θn (rad, comme le rotvec de scipy)',
  'representations.otherWay':
    '{asked} autour de n, c’est {canonical} autour de −n : le vecteur rotation et le quaternion l’écrivent sous cette forme (θ ≤ 180°).',
  'representations.halfTurn':
    '{angle} autour de n et {angle} autour de −n, c’est la même rotation (q et −q, tous deux avec w = 0). Le vecteur rotation et le quaternion prennent {which} = {axis}, la forme canonique : pour un demi-tour, l’axe dont la première composante non nulle est positive.',
  'representations.zeroAxis': 'L’axe ne peut pas être nul : il donne la direction de la rotation.',
  'representations.zeroQuat': 'Le quaternion nul n’est pas une rotation : au moins une composante doit être non nulle.',
  'representations.quaternion': 'Quaternion unitaire q',
  'representations.quatXyzw': 'q = (x, y, z, w)',
  'representations.quatWxyz': 'q = (w, x, y, z)',
  'representations.scalarFirst': 'Scalaire en premier : (w, x, y, z)',
  'representations.scalarFirstNote':
    'w en premier, c’est l’ordre de scalar_first=True dans scipy et du constructeur Quaterniond(w, x, y, z) d’Eigen ; le cours, three.js et gl-matrix mettent w en dernier.',
  'representations.checks': 'Vérifications en direct',
  'representations.checkOrthogonality': '{m}ᵀ{m} = I — plus grand écart {value}',
  'representations.checkDeterminant': 'det {m} = 1 — det {m} = {value}',
  'representations.checkNorm': '‖q‖ = 1 — ‖q‖ = {value}',
  'representations.checksTyped':
    'M est la matrice telle que saisie ; q est celui de sa rotation la plus proche R, celle qu’utilise la page.',
  'representations.notRotation': 'M n’est pas une rotation : {reasons}.',
  'representations.failsOrthogonality': 'MᵀM s’écarte de I jusqu’à {value}',
  'representations.failsDeterminant': 'det M = {value} au lieu de 1',
  'representations.nearestStretch':
    'M est le produit d’une rotation et d’un étirement : M = R D, où D est symétrique définie positive (ses valeurs propres sont les facteurs d’étirement : {stretches}). La page utilise R, la rotation la plus proche de M.',
  'representations.nearestReflectionTie':
    'det M < 0 : M est une réflexion (elle retourne l’espace comme un miroir), ce qu’aucune rotation ne fait. Ses deux plus petits facteurs d’étirement sont égaux (valeurs propres de D {stretches}) : aucune rotation n’est la plus proche, une infinité le sont autant (pour le miroir diag(1, 1, −1) : toute rotation d’angle quelconque autour d’un axe du plan du miroir, l’identité comprise). La page en utilise une, choisie arbitrairement.',
  'representations.nearestReflection':
    'det M < 0 : M est une réflexion (elle retourne l’espace comme un miroir), ce qu’aucune rotation ne fait. Sa rotation la plus proche est le R de la décomposition polaire M = R D, avec det R = +1 ; D est symétrique et porte la réflexion : une valeur propre négative (valeurs propres {stretches}). La page utilise R.',
  'representations.nearestFlat':
    'det M = 0 : M écrase l’espace sur un plan. Sa rotation la plus proche reste unique : le R de la décomposition polaire M = R D (D symétrique, valeurs propres {stretches}, dont une nulle). La page utilise R.',
  'representations.nearestRank1':
    'M est de rang 1 (ses lignes sont parallèles) : elle écrase l’espace sur une droite, et une infinité de rotations en sont à égale distance. La page en utilise une, choisie arbitrairement.',
  'representations.nearestZero':
    'La matrice nulle est à égale distance de toutes les rotations : aucune n’est la plus proche. La page en utilise une, choisie arbitrairement.',
  'representations.tooLarge': '{sign}∞ pour un double (au-delà de 10³⁰⁸)',
  'representations.tooSmall': '0 pour un double, sans être nul (moins de 10⁻³²³)',
  'representations.useNearest': 'Remplacer par la rotation la plus proche',
  'representations.nonUnit':
    '‖q‖ = {norm} : ce n’est pas un quaternion unitaire. La page utilise le quaternion normalisé q/‖q‖ : {normalized}.',
  'representations.passive': 'Vue passive (faire tourner le repère, pas le vecteur)',
  'representations.activeNote':
    'Active : R fait tourner les vecteurs, v′ = R v ; les lignes de Rx(α) sont (1 ; 0 ; 0), (0 ; cos α ; −sin α), (0 ; sin α ; cos α).',
  'representations.passiveNote':
    'Passive : les mêmes nombres font tourner le repère ; la matrice affichée est Rᵀ (les champs ci-dessus contiennent {fields}). La première diapositive du cours sur les angles d’Euler écrit Rx et Rz sous cette forme passive (transposée), et Ry active : la forme passive, c’est la même rotation vue de l’autre côté.',
  'representations.threeOrder': 'Euler de three.js',
  'representations.threeSame': "new THREE.Euler({args}, '{order}') — même ordre que {name}.",
  'representations.threeReversed':
    "new THREE.Euler({args}, '{order}') — l’extrinsèque {name} est l’intrinsèque {order}, angles dans l’ordre inverse.",
  'representations.threeNone':
    'Pas d’ordre three.js : {name} est une convention d’Euler propre (premier axe = dernier), et three.js n’a que des ordres de Tait-Bryan. Utilisez le quaternion : new THREE.Quaternion({quat}).',
  'representations.threeAnglesNote': 'three.js prend les angles par axe (x, y, z), quel que soit l’ordre.',
  'representations.formula': 'De l’axe-angle au quaternion',
  'representations.gimbal':
    'Blocage de cardan : seul {what} est déterminé ; la répartition affichée est une parmi une infinité.',
  'representations.describe': 'un objet auquel on applique la rotation {summary}',
};

export const messages: PageCatalog = { en, fr };

// its keys join the site's MessageKey (src/i18n): every t(key) is type-checked
declare module '../../i18n' {
  interface PageMessages extends Record<keyof typeof en, string> {}
}
