/** The quaternions page's own strings, bundled with this page only (the site's shared ones are in src/i18n). */
import type { PageCatalog } from '../../i18n';

const en = {
  'quaternions.reasonZero': 'expected a non-zero quaternion: (0, 0, 0, 0) is no rotation',
  'quaternions.inputs': 'q₁ and q₂',
  'quaternions.order':
    'Written (x, y, z, w) = x i + y j + z k + w = (n sin(θ/2), cos(θ/2)): the vector part s = (x, y, z) first, the real part w last, as in the lecture, three.js and gl-matrix (some books, and Eigen’s constructor, put w first).',
  'quaternions.quatLabel': 'q{sub} = (x, y, z, w)',
  'quaternions.about': 'about n{sub} = {axis}',
  'quaternions.nonUnit': '‖q{sub}‖ = {norm}: not a unit quaternion, normalized to q{sub}/‖q{sub}‖ = {normalized}.',
  'quaternions.nonUnitMore':
    'The page turns by the normalized one: q{sub} v q{sub}* itself would also scale v by ‖q{sub}‖² = {squared}. The URL keeps what you typed.',
  'quaternions.zero': 'The zero quaternion is no rotation: at least one component must be non-zero.',
  'quaternions.tooLarge': 'Each number must be between −{limit} and {limit}.',
  'quaternions.negate': 'Negate q₁: q₁ → −q₁',
  'quaternions.legend':
    'Left, q₁q₂: the object turned by R₁∘R₂ (R₂ first). Right, q₂q₁: turned by R₂∘R₁. In the middle, v (grey) turned by q₁ into v′ (purple) about the axis n₁.',
  'quaternions.legendProducts': 'q₁q₂ = {p12}; q₂q₁ = {p21}',
  'quaternions.drawnScale': 'v and v′ are drawn at {factor} times their length.',
  'quaternions.describe':
    'two copies of the object, turned by q₁q₂ and by q₂q₁, and v = {v} turned by q₁ into v′ = {vPrime}',
  'quaternions.algebra': 'The algebra of 1, i, j, k',
  'quaternions.tableCaption':
    'Products of 1, i, j, k: the row’s factor on the left, the column’s on the right. Pick a cell.',
  'quaternions.tableCorner': 'row times column',
  'quaternions.cellLabel': '{a} · {b} = {product}',
  'quaternions.pickedSwap': '{a} · {b} = {ab}, but {b} · {a} = {ba}: swapping the factors changes the sign.',
  'quaternions.pickedSquare': '{a} · {b} = {ab}: i, j and k each square to −1.',
  'quaternions.pickedOne': '{a} · {b} = {ab} and {b} · {a} = {ba}: 1 commutes with everything.',
  'quaternions.algebraOf': 'For q₁ as typed:',
  'quaternions.conjugate': 'conjugate q₁* = (−x, −y, −z, w) = {value}',
  'quaternions.norm': 'norm ‖q₁‖ = √(q₁ q₁*) = √(x² + y² + z² + w²) = {value}',
  'quaternions.inverse': 'inverse q₁⁻¹ = q₁*/‖q₁‖² = {value}; check: q₁ q₁⁻¹ = {identity}',
  'quaternions.inverseUnit':
    'inverse q₁⁻¹ = q₁*/‖q₁‖² = {value}, which is q₁* since ‖q₁‖ = 1; check: q₁ q₁⁻¹ = {identity}',
  'quaternions.product': 'The product: q₁q₂ ≠ q₂q₁',
  'quaternions.productCommute': 'The product: here q₁q₂ = q₂q₁',
  'quaternions.productAntiCommute': 'The product: here q₁q₂ = −q₂q₁',
  'quaternions.componentIntro': 'The lecture’s component form, with the numbers of q₁ and q₂ (normalized):',
  'quaternions.vectorIntro':
    'In vector form, with q = (s, w): only the cross product changes when the factors are swapped.',
  'quaternions.symmetric': 's₁w₂ + s₂w₁ = {value} and w₁w₂ − s₁·s₂ = {scalar}: the same in both orders',
  'quaternions.cross': 's₁ × s₂ = {cross12} and s₂ × s₁ = −s₁ × s₂ = {cross21}',
  'quaternions.products': 'q₁q₂ = {p12}; q₂q₁ = {p21}',
  'quaternions.difference': 'q₁q₂ − q₂q₁ = {difference} = 2 (s₁ × s₂, 0) = {twice}',
  'quaternions.commute':
    'Here s₁ × s₂ = 0 (to 10⁻¹² ‖s₁‖ ‖s₂‖): the axes are parallel, or one rotation is the identity (s = 0), so q₁ and q₂ commute.',
  'quaternions.antiCommute':
    'Here w₁ = w₂ = 0 and s₁·s₂ = 0 (to 10⁻¹²): two half turns about perpendicular axes. Then q₂q₁ = −q₁q₂, another quaternion but the same rotation (q and −q are one rotation): R₁R₂ = R₂R₁.',
  'quaternions.composition': 'Composition: q₁q₂ turns like R₁R₂',
  'quaternions.compositionIntro': 'The lecture’s demonstration, since (q₁q₂)* = q₂* q₁*:',
  'quaternions.stepR2': 'R₂ v = q₂ v q₂* = {value}',
  'quaternions.stepR1': 'R₁ (R₂ v) = q₁ (q₂ v q₂*) q₁* = {value}',
  'quaternions.stepProduct': '(q₁q₂) v (q₁q₂)* = {value}: the same vector',
  'quaternions.stepOther':
    'The other order, (q₂q₁) v (q₂q₁)* = R₂ (R₁ v) = {value}, is another vector, {distance} away: the right-hand object is turned otherwise.',
  'quaternions.stepOtherSameV':
    'The other order, (q₂q₁) v (q₂q₁)* = R₂ (R₁ v) = {value}, is the same vector here: this v lies on the one line that both orders take to the same place. Yet the orders are two rotations: the right-hand object is turned otherwise.',
  'quaternions.stepOtherZero':
    'The other order, (q₂q₁) v (q₂q₁)* = R₂ (R₁ v) = {value}, is 0 too: a zero vector is unchanged by any rotation. Yet the orders are two rotations: the right-hand object is turned otherwise.',
  'quaternions.stepOtherCommute':
    'The other order, (q₂q₁) v (q₂q₁)* = R₂ (R₁ v) = {value}, is the same vector: here R₁R₂ = R₂R₁, and the two objects are turned alike.',
  'quaternions.matrixCheck':
    'As matrices, R(q₁q₂) and R₁R₂ differ by at most {error}; R₁R₂ and R₂R₁ differ by up to {order}.',
  'quaternions.rotation': 'Turning a vector: q v q*',
  'quaternions.vLabel': 'v = (x, y, z)',
  'quaternions.stepQv': 'qᵥ = (v, 0) = {value}, a pure quaternion',
  'quaternions.stepLeft': 'q₁ qᵥ = {value}',
  'quaternions.stepResult': '(q₁ qᵥ) q₁* = {value}: real part 0, a pure quaternion (v′, 0), so v′ = {vPrime}',
  'quaternions.lectureForm': 'The lecture expands it with q = (s, w):',
  'quaternions.termScaled': '(w² − ‖s‖²) v = {value}',
  'quaternions.termAlong': '2 (s·v) s = {value}',
  'quaternions.termTurned': '2w (s × v) = {value}',
  'quaternions.termSum': 'sum: v′ = {value}',
  'quaternions.byMatrix': 'R(q₁) v = {value}, with the lecture’s matrix of q₁ (below)',
  'quaternions.agreement': 'The three ways agree to {error}.',
  'quaternions.negation': 'q and −q: one rotation',
  'quaternions.minus':
    '−q₁ = {value}: θ₁ = {angle} about n₁ becomes {minusAngle} about n₁, that is {otherAngle} about −n₁ (n → −n, θ → −θ − {full}; {full} − θ gives the same quaternion: a quaternion’s angle is defined up to 720°).',
  'quaternions.sameR':
    'Each entry of R is a product of two components, or 1 minus such products: negating all four changes none of them: R(−q₁) − R(q₁) = {value}, entry by entry. The button “Negate q₁” leaves the picture as it is.',
  'quaternions.minusR': 'But −q is not −R, which is not a rotation:',
  'quaternions.minusRNote':
    'det(−R) = −1: −R turns space inside out (a rotation, then the reflection v → −v through the centre). No quaternion gives it: q v q* has det ‖q‖⁶ > 0, +1 for a unit q.',
  'quaternions.unit': 'Unit or not',
  'quaternions.unitTyped':
    'q₁ as typed, {typed}, has ‖q₁‖ = {norm}: q₁ v q₁* turns v and also scales it by ‖q₁‖². The page turns by q₁/‖q₁‖, a unit quaternion.',
  'quaternions.unitExample':
    'q₁ is a unit quaternion. Doubled, 2q₁ = {q} is not: (2q₁) v (2q₁)* turns v and also scales it by ‖2q₁‖². Type a non-unit q₁ to see it with your numbers.',
  'quaternions.unitNumbers': 'q v q* = {result} = {factor} × R v, with R v = {rotated}',
  'quaternions.unitWhy':
    'The lecture’s correspondences hold for unit quaternions only. q v q⁻¹, with q⁻¹ = q*/‖q‖², turns without scaling for any q ≠ 0; dividing q by ‖q‖ is the usual cure.',
  'quaternions.matrix': 'Quaternion ↔ matrix',
  'quaternions.matrixIntro': 'The lecture’s matrix of the unit quaternion q = (x, y, z, w), here for q₁:',
  'quaternions.shortcutIntro': 'From M back to q, the shortcut of the lecture’s part on affine transformations:',
  'quaternions.trace': 'trace M = {trace}; 1 + trace = {onePlus}; r = {r}',
  'quaternions.exact': 'Both results are compared with q₁/‖q₁‖ itself, taken with w ≥ 0: {q}',
  'quaternions.shortcutResult': 'Shortcut: q = {q}, off by {error} ({lost})',
  'quaternions.shortcutNegative':
    'Shortcut: 1 + trace = {onePlus} is below 0 (rounding), so r = √(1 + trace) is no real number: no result at all.',
  'quaternions.shortcutZero': 'Shortcut: r = 0, and it divides by 2r = 0: no result at all.',
  'quaternions.appResult':
    'This site (quat.fromMat3) takes the root of the largest of 4w², 4x², 4y², 4z², here {branch}: q = {q}, off by {error} ({lost})',
  'quaternions.lostDigits': 'about {count} of the 16 digits lost',
  'quaternions.lostNone': 'no digit lost',
  'quaternions.lostAll': 'every digit lost',
  'quaternions.shortcutWhy':
    'As θ → 180°, trace → −1 and r → 0: the shortcut divides the rounding errors of M (about 10⁻¹⁶) by a small r, and at 180° it has nothing left to divide by. The largest of the four terms is at least 1 (they add up to 4), so the site’s branch never divides by a small number.',
  'quaternions.near180': 'θ₁ = {angle}, nearly a half turn',
  'quaternions.at180': 'θ₁ = {angle}',
  'quaternions.picture': 'A picture of q₁',
  'quaternions.pictureIntro':
    'A unit quaternion is a point of the sphere S³ in 4D. Drawn here: its vector part s = n sin(θ/2) as a point of the unit ball (seen from where the 3D view starts), and w = cos(θ/2) on a gauge. ‖s‖² + w² = 1: the nearer s is to the ball’s surface, the nearer w is to 0.',
  'quaternions.pictureValues': 's₁ = {s}, ‖s₁‖ = |sin(θ₁/2)| = {length}; w₁ = cos(θ₁/2) = {w}',
  'quaternions.pictureMinus':
    '−q₁, the same rotation, is the opposite point: −s₁ on the other side of the centre (open dot) and −w₁ on the gauge.',
  'quaternions.pictureLabel':
    'The unit ball with s₁ = {s} and the opposite point −s₁; the gauge with w₁ = {w} and −w₁.',
} as const;

const fr: Record<keyof typeof en, string> = {
  'quaternions.reasonZero': 'il faut un quaternion non nul : (0, 0, 0, 0) n’est pas une rotation',
  'quaternions.inputs': 'q₁ et q₂',
  'quaternions.order':
    'On écrit (x, y, z, w) = x i + y j + z k + w = (n sin(θ/2), cos(θ/2)) : la partie vectorielle s = (x, y, z) d’abord, la partie réelle w en dernier, comme dans le cours, three.js et gl-matrix (certains livres, et le constructeur d’Eigen, mettent w en premier).',
  'quaternions.quatLabel': 'q{sub} = (x, y, z, w)',
  'quaternions.about': 'autour de n{sub} = {axis}',
  'quaternions.nonUnit':
    '‖q{sub}‖ = {norm} : ce n’est pas un quaternion unitaire ; on le normalise : q{sub}/‖q{sub}‖ = {normalized}.',
  'quaternions.nonUnitMore':
    'La page fait tourner avec le quaternion normalisé : q{sub} v q{sub}* lui-même multiplierait aussi la longueur de v par ‖q{sub}‖² = {squared}. L’URL garde ce que vous avez tapé.',
  'quaternions.zero': 'Le quaternion nul n’est pas une rotation : au moins une composante doit être non nulle.',
  'quaternions.tooLarge': 'Chaque nombre doit être compris entre −{limit} et {limit}.',
  'quaternions.negate': 'Changer q₁ en −q₁',
  'quaternions.legend':
    'À gauche, q₁q₂ : l’objet tourné par R₁∘R₂ (R₂ d’abord). À droite, q₂q₁ : tourné par R₂∘R₁. Au centre, v (gris), que q₁ fait tourner en v′ (violet) autour de l’axe n₁.',
  'quaternions.legendProducts': 'q₁q₂ = {p12} ; q₂q₁ = {p21}',
  'quaternions.drawnScale': 'v et v′ sont dessinés à {factor} fois leur longueur.',
  'quaternions.describe':
    'deux copies de l’objet, tournées par q₁q₂ et par q₂q₁, et v = {v}, que q₁ fait tourner en v′ = {vPrime}',
  'quaternions.algebra': 'L’algèbre de 1, i, j, k',
  'quaternions.tableCaption':
    'Produits de 1, i, j, k : le facteur de la ligne à gauche, celui de la colonne à droite. Choisissez une case.',
  'quaternions.tableCorner': 'ligne fois colonne',
  'quaternions.cellLabel': '{a} · {b} = {product}',
  'quaternions.pickedSwap': '{a} · {b} = {ab}, mais {b} · {a} = {ba} : échanger les facteurs change le signe.',
  'quaternions.pickedSquare': '{a} · {b} = {ab} : i, j et k ont chacun −1 pour carré.',
  'quaternions.pickedOne': '{a} · {b} = {ab} et {b} · {a} = {ba} : 1 commute avec tout.',
  'quaternions.algebraOf': 'Pour q₁ tel qu’il a été tapé :',
  'quaternions.conjugate': 'conjugué q₁* = (−x, −y, −z, w) = {value}',
  'quaternions.norm': 'norme ‖q₁‖ = √(q₁ q₁*) = √(x² + y² + z² + w²) = {value}',
  'quaternions.inverse': 'inverse q₁⁻¹ = q₁*/‖q₁‖² = {value} ; vérification : q₁ q₁⁻¹ = {identity}',
  'quaternions.inverseUnit':
    'inverse q₁⁻¹ = q₁*/‖q₁‖² = {value}, c’est-à-dire q₁* puisque ‖q₁‖ = 1 ; vérification : q₁ q₁⁻¹ = {identity}',
  'quaternions.product': 'Le produit : q₁q₂ ≠ q₂q₁',
  'quaternions.productCommute': 'Le produit : ici q₁q₂ = q₂q₁',
  'quaternions.productAntiCommute': 'Le produit : ici q₁q₂ = −q₂q₁',
  'quaternions.componentIntro': 'La forme par composantes du cours, avec les nombres de q₁ et q₂ (normalisés) :',
  'quaternions.vectorIntro':
    'En forme vectorielle, avec q = (s, w) : seul le produit vectoriel change quand on échange les facteurs.',
  'quaternions.symmetric': 's₁w₂ + s₂w₁ = {value} et w₁w₂ − s₁·s₂ = {scalar} : les mêmes dans les deux ordres',
  'quaternions.cross': 's₁ × s₂ = {cross12} et s₂ × s₁ = −s₁ × s₂ = {cross21}',
  'quaternions.products': 'q₁q₂ = {p12} ; q₂q₁ = {p21}',
  'quaternions.difference': 'q₁q₂ − q₂q₁ = {difference} = 2 (s₁ × s₂, 0) = {twice}',
  'quaternions.commute':
    'Ici s₁ × s₂ = 0 (à 10⁻¹² ‖s₁‖ ‖s₂‖ près) : les axes sont parallèles, ou l’une des rotations est l’identité (s = 0) ; q₁ et q₂ commutent donc.',
  'quaternions.antiCommute':
    'Ici w₁ = w₂ = 0 et s₁·s₂ = 0 (à 10⁻¹² près) : deux demi-tours autour d’axes perpendiculaires. Alors q₂q₁ = −q₁q₂ : un autre quaternion, mais la même rotation (q et −q donnent la même) ; R₁R₂ = R₂R₁.',
  'quaternions.composition': 'Composition : q₁q₂ tourne comme R₁R₂',
  'quaternions.compositionIntro': 'La démonstration du cours, puisque (q₁q₂)* = q₂* q₁* :',
  'quaternions.stepR2': 'R₂ v = q₂ v q₂* = {value}',
  'quaternions.stepR1': 'R₁ (R₂ v) = q₁ (q₂ v q₂*) q₁* = {value}',
  'quaternions.stepProduct': '(q₁q₂) v (q₁q₂)* = {value} : le même vecteur',
  'quaternions.stepOther':
    'Dans l’autre ordre, (q₂q₁) v (q₂q₁)* = R₂ (R₁ v) = {value} est un autre vecteur, à {distance} du premier : l’objet de droite est tourné autrement.',
  'quaternions.stepOtherSameV':
    'Dans l’autre ordre, (q₂q₁) v (q₂q₁)* = R₂ (R₁ v) = {value} est ici le même vecteur : ce v est sur la seule droite que les deux ordres envoient au même endroit. Ce sont pourtant deux rotations différentes : l’objet de droite est tourné autrement.',
  'quaternions.stepOtherZero':
    'Dans l’autre ordre, (q₂q₁) v (q₂q₁)* = R₂ (R₁ v) = {value} est nul lui aussi : aucune rotation ne change le vecteur nul. Ce sont pourtant deux rotations différentes : l’objet de droite est tourné autrement.',
  'quaternions.stepOtherCommute':
    'Dans l’autre ordre, (q₂q₁) v (q₂q₁)* = R₂ (R₁ v) = {value} est le même vecteur : ici R₁R₂ = R₂R₁, et les deux objets sont tournés de la même façon.',
  'quaternions.matrixCheck':
    'En matrices, R(q₁q₂) et R₁R₂ diffèrent d’au plus {error} ; entre R₁R₂ et R₂R₁, l’écart atteint {order}.',
  'quaternions.rotation': 'Faire tourner un vecteur : q v q*',
  'quaternions.vLabel': 'v = (x, y, z)',
  'quaternions.stepQv': 'qᵥ = (v, 0) = {value}, un quaternion pur',
  'quaternions.stepLeft': 'q₁ qᵥ = {value}',
  'quaternions.stepResult':
    '(q₁ qᵥ) q₁* = {value} : sa partie réelle est nulle, c’est un quaternion pur (v′, 0), donc v′ = {vPrime}',
  'quaternions.lectureForm': 'Le cours le développe avec q = (s, w) :',
  'quaternions.termScaled': '(w² − ‖s‖²) v = {value}',
  'quaternions.termAlong': '2 (s·v) s = {value}',
  'quaternions.termTurned': '2w (s × v) = {value}',
  'quaternions.termSum': 'somme : v′ = {value}',
  'quaternions.byMatrix': 'R(q₁) v = {value}, avec la matrice de q₁ du cours (plus bas)',
  'quaternions.agreement': 'Les trois calculs concordent à {error} près.',
  'quaternions.negation': 'q et −q : une seule rotation',
  'quaternions.minus':
    '−q₁ = {value} : θ₁ = {angle} autour de n₁ devient {minusAngle} autour de n₁, c’est-à-dire {otherAngle} autour de −n₁ (n → −n, θ → −θ − {full} ; {full} − θ donne le même quaternion : l’angle d’un quaternion est défini à 720° près).',
  'quaternions.sameR':
    'Chaque coefficient de R est un produit de deux composantes, ou 1 moins de tels produits : changer le signe des quatre n’en change aucun : R(−q₁) − R(q₁) = {value}, coefficient par coefficient. Le bouton « Changer q₁ en −q₁ » laisse l’image telle quelle.',
  'quaternions.minusR': 'Mais −q n’est pas −R, qui n’est pas une rotation :',
  'quaternions.minusRNote':
    'det(−R) = −1 : −R renverse l’orientation de l’espace (une rotation suivie de la symétrie centrale v → −v). Aucun quaternion ne la donne : q v q* a pour déterminant ‖q‖⁶ > 0, soit +1 pour un q unitaire.',
  'quaternions.unit': 'Unitaire ou non',
  'quaternions.unitTyped':
    'q₁ tel qu’il a été tapé, {typed}, a pour norme ‖q₁‖ = {norm} : q₁ v q₁* fait tourner v et multiplie aussi sa longueur par ‖q₁‖². La page fait tourner avec q₁/‖q₁‖, un quaternion unitaire.',
  'quaternions.unitExample':
    'q₁ est un quaternion unitaire. Doublé, 2q₁ = {q} ne l’est plus : (2q₁) v (2q₁)* fait tourner v et multiplie aussi sa longueur par ‖2q₁‖². Tapez un q₁ non unitaire pour le voir avec vos nombres.',
  'quaternions.unitNumbers': 'q v q* = {result} = {factor} × R v, avec R v = {rotated}',
  'quaternions.unitWhy':
    'Les correspondances du cours ne valent que pour des quaternions unitaires. q v q⁻¹, avec q⁻¹ = q*/‖q‖², fait tourner sans changer les longueurs pour tout q ≠ 0 ; diviser q par ‖q‖ est le remède habituel.',
  'quaternions.matrix': 'Quaternion ↔ matrice',
  'quaternions.matrixIntro': 'La matrice du cours pour le quaternion unitaire q = (x, y, z, w), ici pour q₁ :',
  'quaternions.shortcutIntro': 'De M vers q, le raccourci de la partie du cours sur les transformations affines :',
  'quaternions.trace': 'trace M = {trace} ; 1 + trace = {onePlus} ; r = {r}',
  'quaternions.exact': 'Les deux résultats sont comparés à q₁/‖q₁‖ lui-même, pris avec w ≥ 0 : {q}',
  'quaternions.shortcutResult': 'Raccourci : q = {q}, écart {error} ({lost})',
  'quaternions.shortcutNegative':
    'Raccourci : 1 + trace = {onePlus} est négatif (arrondis), donc r = √(1 + trace) n’est pas un nombre réel : aucun résultat.',
  'quaternions.shortcutZero': 'Raccourci : r = 0, et il divise par 2r = 0 : aucun résultat.',
  'quaternions.appResult':
    'Ce site (quat.fromMat3) prend la racine du plus grand de 4w², 4x², 4y², 4z², ici {branch} : q = {q}, écart {error} ({lost})',
  'quaternions.lostDigits': 'environ {count} des 16 chiffres perdus',
  'quaternions.lostNone': 'aucun chiffre perdu',
  'quaternions.lostAll': 'tous les chiffres perdus',
  'quaternions.shortcutWhy':
    'Quand θ → 180°, trace → −1 et r → 0 : le raccourci divise les erreurs d’arrondi de M (environ 10⁻¹⁶) par un petit r, et à 180° il n’a plus rien par quoi diviser. Le plus grand des quatre termes vaut au moins 1 (leur somme fait 4) : la branche du site ne divise jamais par un petit nombre.',
  'quaternions.near180': 'θ₁ = {angle}, presque un demi-tour',
  'quaternions.at180': 'θ₁ = {angle}',
  'quaternions.picture': 'Une image de q₁',
  'quaternions.pictureIntro':
    'Un quaternion unitaire est un point de la sphère S³, en dimension 4. Ici, sa partie vectorielle s = n sin(θ/2) est un point de la boule unité (vue depuis la direction de départ de la vue 3D), et w = cos(θ/2) est sur une jauge. ‖s‖² + w² = 1 : plus s est près du bord de la boule, plus w est près de 0.',
  'quaternions.pictureValues': 's₁ = {s}, ‖s₁‖ = |sin(θ₁/2)| = {length} ; w₁ = cos(θ₁/2) = {w}',
  'quaternions.pictureMinus':
    '−q₁, la même rotation, est le point opposé : −s₁ de l’autre côté du centre (point creux) et −w₁ sur la jauge.',
  'quaternions.pictureLabel': 'La boule unité avec s₁ = {s} et le point opposé −s₁ ; la jauge avec w₁ = {w} et −w₁.',
};

export const messages: PageCatalog = { en, fr };

// its keys join the site's MessageKey (src/i18n): every t(key) is type-checked
declare module '../../i18n' {
  interface PageMessages extends Record<keyof typeof en, string> {}
}
