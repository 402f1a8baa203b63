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
  // the S³ view (issue 25)
  'quaternions.view': 'View',
  'quaternions.viewProducts': 'q₁q₂, q₂q₁ and v',
  'quaternions.viewS3': 'S³ (stereographic, from −1)',
  'quaternions.s3Legend':
    'S³ seen from −1: q₁ (large dot) and −q₁ (small dot), the identity 1 at the origin, the unit sphere |p| = 1 of the half turns (w = 0), the line of n₁ that q(θ) runs along, and the object turned by q(θ).',
  'quaternions.describeS3':
    'the stereographic projection of S³ from −1: q₁ at {p}, −q₁ at {minus}, and q(θ) at {family} for θ = {theta}',
  'quaternions.s3Heading': 'S³, seen from −1',
  'quaternions.s3Intro':
    'A unit quaternion is a point of the sphere S³, in four dimensions. The stereographic projection from −1, p(q) = (x, y, z)/(1 + w), draws it in 3D: the identity 1 at the origin, the rotation by θ about n at tan(θ/4) n, the half turns (w = 0) on the unit sphere |p| = 1, and −q at p(−q) = −p(q)/|p(q)|². Only −1 itself has no point: the projection is from there.',
  'quaternions.s3Values': '{q1}; {minus}',
  'quaternions.s3Point': 'p(q₁) = {p}, |p(q₁)| = {length}',
  'quaternions.s3NoImage': 'q₁ = −1: p(q₁) has no image (the projection is from −1)',
  'quaternions.s3NoImageRounding': 'q₁ is −1 to rounding (1 + w₁ = 0 in floating point): p(q₁) has no image',
  'quaternions.s3MinusPoint': 'p(−q₁) = −p/|p|² = {minus}, |p(−q₁)| = {minusLength}',
  'quaternions.s3MinusOrigin': 'p(−q₁) = p(1) = (0, 0, 0), the origin',
  'quaternions.s3MinusDirect': 'p(−q₁) = (x, y, z)/(1 + w) = {minus}, the origin to rounding',
  'quaternions.s3MinusNoImage': '−q₁ = −1: p(−q₁) has no image',
  'quaternions.s3MinusNoImageRounding': '−q₁ is −1 to rounding (1 + w = 0 in floating point): p(−q₁) has no image',
  'quaternions.s3NoPoint': 'no image (q = −1)',
  'quaternions.s3Distance': 'θ₁ = {theta} about n₁ = {axis}: p(q₁) = tan(θ₁/4) n₁, tan(θ₁/4) = {tan}.',
  'quaternions.s3DistanceNone':
    'θ₁ = {theta} about n₁ = {axis}: tan(θ₁/4) = tan 90° has no value, and p(q₁) has no image.',
  'quaternions.s3SphereName': '|p| = 1: w = 0',
  'quaternions.s3IdentityRounding':
    'q₁ is 1 to rounding: its point is at the origin to rounding; −q₁ is −1 to rounding (1 + w = 0 in floating point), with no image.',
  'quaternions.s3MinusOneRounding':
    'q₁ is −1 to rounding (1 + w₁ = 0 in floating point): it has no image; −q₁ is 1 to rounding, its point at the origin to rounding.',
  'quaternions.s3Identity':
    'q₁ = 1, the identity: its point is the origin; −q₁ = −1 has none (the projection is from it).',
  'quaternions.s3MinusOne':
    'q₁ = −1, the identity rotation with the other sign: it has no point (the projection is from it); −q₁ = 1 is the origin.',
  'quaternions.s3HalfTurn':
    'q₁ is a half turn (w₁ = 0): its point is on the unit sphere, and so is −q₁’s, opposite it.',
  'quaternions.s3Inside': 'w₁ > 0 (|θ₁| < 180°): p(q₁) is inside the unit sphere, p(−q₁) outside.',
  'quaternions.s3Outside': 'w₁ < 0 (180° < |θ₁| < 360°): p(q₁) is outside the unit sphere, p(−q₁) inside.',
  'quaternions.s3OffPicture': '{which} is off the picture: the view draws |p| ≤ {radius}.',
  'quaternions.s3Family':
    'In the S³ view, t runs the family q(θ) = (n₁ sin(θ/2), cos(θ/2)) for θ = 720° × t: the object comes back at θ = 360°, its point only at 720°.',
  'quaternions.familyPlay': 'Play θ from 0 to 720°',
  'quaternions.familyValues': 'θ = 720° × t = {theta}: q(θ) = {q}; p(q(θ)) = tan(θ/4) n₁ = {p}',
  'quaternions.familyValuesNone': 'θ = 720° × t = {theta}: q(θ) = {q}; p(q(θ)) has no image (1 + w = 0)',
  'quaternions.familyStart': 'θ = 0: q = 1, the object as it was, its point at the origin.',
  'quaternions.familyFirst': 'The object is turned by θ; its point runs out along n₁, tan(θ/4) = {tan}.',
  'quaternions.familyObjectBack':
    'θ = 360°: the object is back where it started (R = I), but q = −1: its point is not back, it has run off to infinity along n₁ and comes back from the other side.',
  'quaternions.familySecond':
    'The object is turned as at θ − 360° = {earlier}, but q(θ) = −q(θ − 360°): the other point, tan(θ/4) = {tan} instead of {tanEarlier}.',
  'quaternions.familyBothBack':
    'θ = 720°: q = 1 again, the object and its point are both back. Two turns of the object, one loop of S³: the double cover.',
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
  // la vue S³ (issue 25)
  'quaternions.view': 'Vue',
  'quaternions.viewProducts': 'q₁q₂, q₂q₁ et v',
  'quaternions.viewS3': 'S³ (stéréographique, depuis −1)',
  'quaternions.s3Legend':
    'S³ vue depuis −1 : q₁ (gros point) et −q₁ (petit point), l’identité 1 à l’origine, la sphère unité |p| = 1 des demi-tours (w = 0), la droite de n₁ que parcourt q(θ), et l’objet tourné par q(θ).',
  'quaternions.describeS3':
    'la projection stéréographique de S³ depuis −1 : q₁ en {p}, −q₁ en {minus}, et q(θ) en {family} pour θ = {theta}',
  'quaternions.s3Heading': 'S³, vue depuis −1',
  'quaternions.s3Intro':
    'Un quaternion unitaire est un point de la sphère S³, en dimension 4. La projection stéréographique depuis −1, p(q) = (x, y, z)/(1 + w), le dessine en 3D : l’identité 1 à l’origine, la rotation d’angle θ autour de n en tan(θ/4) n, les demi-tours (w = 0) sur la sphère unité |p| = 1, et −q en p(−q) = −p(q)/|p(q)|². Seul −1 n’a pas de point : on projette depuis lui.',
  'quaternions.s3Values': '{q1} ; {minus}',
  'quaternions.s3Point': 'p(q₁) = {p}, |p(q₁)| = {length}',
  'quaternions.s3NoImage': 'q₁ = −1 : p(q₁) n’a pas d’image (on projette depuis −1)',
  'quaternions.s3NoImageRounding':
    'q₁ vaut −1 aux arrondis près (1 + w₁ = 0 en virgule flottante) : p(q₁) n’a pas d’image',
  'quaternions.s3MinusPoint': 'p(−q₁) = −p/|p|² = {minus}, |p(−q₁)| = {minusLength}',
  'quaternions.s3MinusOrigin': 'p(−q₁) = p(1) = (0, 0, 0), l’origine',
  'quaternions.s3MinusDirect': 'p(−q₁) = (x, y, z)/(1 + w) = {minus}, l’origine aux arrondis près',
  'quaternions.s3MinusNoImage': '−q₁ = −1 : p(−q₁) n’a pas d’image',
  'quaternions.s3MinusNoImageRounding':
    '−q₁ vaut −1 aux arrondis près (1 + w = 0 en virgule flottante) : p(−q₁) n’a pas d’image',
  'quaternions.s3NoPoint': 'pas d’image (q = −1)',
  'quaternions.s3Distance': 'θ₁ = {theta} autour de n₁ = {axis} : p(q₁) = tan(θ₁/4) n₁, tan(θ₁/4) = {tan}.',
  'quaternions.s3DistanceNone':
    'θ₁ = {theta} autour de n₁ = {axis} : tan(θ₁/4) = tan 90° n’existe pas, et p(q₁) n’a pas d’image.',
  'quaternions.s3SphereName': '|p| = 1 : w = 0',
  'quaternions.s3IdentityRounding':
    'q₁ vaut 1 aux arrondis près : son point est à l’origine aux arrondis près ; −q₁ vaut −1 aux arrondis près (1 + w = 0 en virgule flottante) et n’a pas d’image.',
  'quaternions.s3MinusOneRounding':
    'q₁ vaut −1 aux arrondis près (1 + w₁ = 0 en virgule flottante) : il n’a pas d’image ; −q₁ vaut 1 aux arrondis près, son point à l’origine aux arrondis près.',
  'quaternions.s3Identity':
    'q₁ = 1, l’identité : son point est l’origine ; −q₁ = −1 n’en a pas (on projette depuis lui).',
  'quaternions.s3MinusOne':
    'q₁ = −1, la rotation identité avec l’autre signe : il n’a pas de point (on projette depuis lui) ; −q₁ = 1 est l’origine.',
  'quaternions.s3HalfTurn':
    'q₁ est un demi-tour (w₁ = 0) : son point est sur la sphère unité, et celui de −q₁ aussi, à l’opposé.',
  'quaternions.s3Inside': 'w₁ > 0 (|θ₁| < 180°) : p(q₁) est dans la sphère unité, p(−q₁) à l’extérieur.',
  'quaternions.s3Outside': 'w₁ < 0 (180° < |θ₁| < 360°) : p(q₁) est hors de la sphère unité, p(−q₁) à l’intérieur.',
  'quaternions.s3OffPicture': '{which} sort de l’image : la vue dessine |p| ≤ {radius}.',
  'quaternions.s3Family':
    'Dans la vue S³, t parcourt la famille q(θ) = (n₁ sin(θ/2), cos(θ/2)) pour θ = 720° × t : l’objet revient à θ = 360°, son point seulement à 720°.',
  'quaternions.familyPlay': 'Lancer θ de 0 à 720°',
  'quaternions.familyValues': 'θ = 720° × t = {theta} : q(θ) = {q} ; p(q(θ)) = tan(θ/4) n₁ = {p}',
  'quaternions.familyValuesNone': 'θ = 720° × t = {theta} : q(θ) = {q} ; p(q(θ)) n’a pas d’image (1 + w = 0)',
  'quaternions.familyStart': 'θ = 0 : q = 1, l’objet tel qu’il était, son point à l’origine.',
  'quaternions.familyFirst': 'L’objet a tourné de θ ; son point s’éloigne le long de n₁, tan(θ/4) = {tan}.',
  'quaternions.familyObjectBack':
    'θ = 360° : l’objet est revenu à sa position de départ (R = I), mais q = −1 : son point, lui, n’est pas revenu ; il est parti à l’infini le long de n₁ et revient de l’autre côté.',
  'quaternions.familySecond':
    'L’objet est tourné comme en θ − 360° = {earlier}, mais q(θ) = −q(θ − 360°) : c’est l’autre point, tan(θ/4) = {tan} au lieu de {tanEarlier}.',
  'quaternions.familyBothBack':
    'θ = 720° : q = 1 de nouveau, l’objet et son point sont tous deux revenus. Deux tours de l’objet, une seule boucle sur S³ : le revêtement double.',
};

export const messages: PageCatalog = { en, fr };

// its keys join the site's MessageKey (src/i18n): every t(key) is type-checked
declare module '../../i18n' {
  interface PageMessages extends Record<keyof typeof en, string> {}
}
