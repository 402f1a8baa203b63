/** The interpolation page's own strings, bundled with this page only (the site's shared ones are in src/i18n). */
import type { PageCatalog } from '../../i18n';

const en = {
  'interpolation.matrix': 'Matrix lerp',
  'interpolation.euler': 'Euler lerp',
  'interpolation.matrixLabel': 'Matrix lerp',
  'interpolation.eulerLabel': 'Euler lerp',
  'interpolation.lerp': 'LERP',
  'interpolation.slerp': 'SLERP',
  'interpolation.method': 'Method',
  'interpolation.angleFromStart': 'Angle from R1',
  'interpolation.speed': 'Speed ({unit})',
  'interpolation.perTDeg': '° per unit of t',
  'interpolation.perTRad': 'rad per unit of t',
  'interpolation.atT': 'At t = {t}',
  'interpolation.matrixNote': 'Matrix lerp: det M = {det}, max |MᵀM − I| = {error}: not a rotation.',
  'interpolation.matrixNoteRotation':
    'Matrix lerp: det M = {det}, max |MᵀM − I| = {error}: a rotation here, as at the ends (and all along when they are equal).',
  'interpolation.totalTurn': 'Turn in all',
  'interpolation.undefined': 'undefined',
  'interpolation.jump':
    '{method} jumps {jump} between t = {from} and t = {to}, across the t where it is undefined: its turn in all includes the jump.',
  'interpolation.describe':
    'four copies of the object on their unit spheres at t = {t}: matrix lerp (det {det}), Euler lerp {euler}, LERP {lerp}, SLERP {slerp} from the start',
  'interpolation.ends': 'The two orientations',
  'interpolation.startIntro':
    'Start R1 = q1 (the sliders), end R2 = q2 (typed), as Euler angles of one convention. At t = 0 every body shows R1, at t = 1 R2: there, drag a body to turn that end.',
  'interpolation.to': 'End R2 (α, β, γ)',
  'interpolation.canonicalFrom':
    'R1 = {typed}: the angles as typed. Within the sliders’ ranges the same orientation is {canonical}; the Euler lerp starts from the typed angles.',
  'interpolation.canonicalTo':
    'R2 = {typed}: the angles as typed. Within the sliders’ ranges the same orientation is {canonical}; the Euler lerp ends at the typed angles.',
  'interpolation.presets': 'Examples',
  'interpolation.presetLecture': 'The lecture’s comparison',
  'interpolation.presetGimbal': 'Near gimbal lock',
  'interpolation.presetOpposite': 'Nearly opposite quaternions',
  'interpolation.presetIdentical': 'Identical ends',
  'interpolation.play': 'Play all four',
  'interpolation.plots': 'Over t, from 0 to 1',
  'interpolation.plotsIntro':
    'The vertical line is the current t; hover a plot to read any t. The angle from R1 is that of the rotation R1ᵀR(t), from 0° to 180°: a path longer than a half turn comes back down.',
  'interpolation.lectureSlip':
    'The lecture’s slide writes t R1 + (1 − t) R2, which starts at R2: the same segment run backwards. Either way, the object shrinks and shears in between.',
  'interpolation.speedPlot': 'Angular speed: how fast the object turns',
  'interpolation.anglePlot': 'Angle from the start R1',
  'interpolation.matrixPlot': 'Matrix lerp: how far from a rotation',
  'interpolation.matrixPlotY': 'det, max |MᵀM − I|',
  'interpolation.orthogonality': 'max |MᵀM − I|',
  'interpolation.detSeries': 'det M(t)',
  'interpolation.shortestHeading': 'Shortest path: q2 or −q2',
  'interpolation.shortest': 'Shortest path (if q1 · q2 < 0, use −q2)',
  'interpolation.dot': 'q1 · q2 = {dot}, with q1 = {q1}, q2 = {q2}',
  'interpolation.bothWays':
    'q1 · q2 < 0: the two ways round from R1 to R2 are q1 → q2, a turn of {long} (360° − θ), and q1 → −q2, a turn of θ = {theta}.',
  'interpolation.oneWay': 'q1 · q2 ≥ 0: q1 → q2 is already the short way, θ = {theta}; the check changes nothing.',
  'interpolation.takesShort':
    'Checked: LERP and SLERP use −q2 and turn θ = {theta}. The dashed grey line in the SLERP view is the long way, {long}.',
  'interpolation.takesLong':
    'Not checked: LERP and SLERP go the long way, q1 → q2, a turn of {long}. The dashed grey line in the SLERP view is the short way, θ = {theta}.',
  'interpolation.codeLabel': 'The lecture’s algorithm',
  'interpolation.minusQ':
    '−q2 is the same rotation as q2 (axis −n, angle 360° − θ), but not the matrix −R2: it is another path in the 4D space of quaternions.',
  'interpolation.minusDet': 'det(−R2) = {det}: −R2 is a reflection, not a rotation.',
  'interpolation.notAffected': 'The Euler lerp and the matrix lerp use no quaternion: the check does not change them.',
  'interpolation.slerpHeading': 'SLERP with its numbers, and on the manifold',
  'interpolation.slerpNote':
    'Ω = {omega} is the angle between the quaternions in 4D; the object turns 2Ω = {twice}, at a constant speed.',
  'interpolation.omegaZero':
    'Ω = 0: both ends are the same, sin Ω = 0, and SLERP is q1 for every t (the weights tend to 1 − t and t).',
  'interpolation.manifoldIntro':
    'The lecture’s interpolation on the manifold of rotations, computed through axis-angle (log R1ᵀR2 is the rotation (n, θ) from R1 to R2):',
  'interpolation.manifoldSame': 'Its largest difference from SLERP’s matrix at this t: {difference}. It is SLERP.',
  'interpolation.manifoldHalfTurn':
    'Its largest difference from SLERP’s matrix at this t: {difference}. Here θ = 180°: both ways round are as short, and log turns about the axis opposite to SLERP’s (the same ends, another path).',
  'interpolation.manifoldShort':
    'Its largest difference from SLERP’s matrix by the short way at this t: {difference} (log turns the short way; the SLERP above goes the long way).',
  'interpolation.numbers': 'The numbers at t',
  'interpolation.numbersIntro':
    'At t = {t}, each method’s orientation: the matrix lerp’s matrix as it is, the quaternion (x, y, z, w) of the other three.',
  'interpolation.matrixNumbers':
    'det M = {det}; max |MᵀM − I| = {error}; the traced point is at distance {length} from the centre (1 on the sphere). Its angle and speed are those of its polar rotation (undefined where det = 0).',
  'interpolation.eulerAngles': 'Angles (α, β, γ) at t: {angles}',
  // many keys (issue 25, part 2)
  'interpolation.keysHeading': 'Many keys',
  'interpolation.keysIntro':
    'An animator has more than two orientations. Give 2 to 8 keys as Euler angles of the convention above, in degrees, written as in the URL (α,β,γ; α,β,γ; …, dot decimals): t then runs from 0 to n − 1, key i at t = i. Piecewise SLERP goes from key to key by the shortest path (each key sign-aligned to the previous one); SQUAD (Shoemake 1987) bends the path between the keys so that the angular velocity does not jump at them.',
  'interpolation.keysField': 'Keys (α,β,γ; α,β,γ; …) in degrees',
  'interpolation.keysHint': 'For example 0,0,0; 0,0,90; 60,0,90. Press Enter to apply them.',
  'interpolation.keysReason':
    'expected {min} to {max} triples α,β,γ separated by “;” (or, without “;”, {minNumbers} to {maxNumbers} numbers taken three by three), each angle a number between −10000 and 10000',
  'interpolation.keysExample': 'Four keys',
  'interpolation.keysRange':
    'With {n} keys, t runs from 0 to {max}. A t outside {interval} is refused, with a notice: no extrapolation beyond the first and last keys.',
  'interpolation.keySlerp': 'Piecewise SLERP',
  'interpolation.squad': 'SQUAD',
  'interpolation.keysAt': 'At t = {t}: segment from key {from} to key {to}',
  'interpolation.keysJump':
    'Piecewise SLERP’s angular speed jumps at key {key}: {before} before, {after} after (a change of {jump}).',
  'interpolation.keysNoJump':
    'Piecewise SLERP’s angular speed does not jump at any key: on either side of each key, its speeds agree to the digit shown (they differ by less than {tolerance}).',
  'interpolation.squadSmooth':
    'SQUAD’s angular speed is continuous at every key: just before and just after a key, its values differ by at most {change}, an error of the numerical computation.',
  'interpolation.squadNotSmooth':
    'SQUAD’s speeds just before and just after a key differ by up to {change} here, more than {tolerance}.',
  'interpolation.keysApart': 'At t = {t}, SQUAD is {angle} from piecewise SLERP; both pass through every key.',
  'interpolation.keysSpeedPlot': 'Angular speed through the keys',
  'interpolation.keysPlotIntro':
    'Piecewise SLERP turns at a constant speed on each segment; that speed changes at a key where the segments turn different angles. SQUAD’s speed changes without a jump (its curve may still have a corner at a key).',
  'interpolation.keysPlay': 'Play both',
  'interpolation.keysPlots': 'Over t, from 0 to {max}',
  'interpolation.keysDescribe':
    'two copies of the object at t = {t}: piecewise SLERP and SQUAD through {n} keys, {apart} apart, with their paths and the keys',
} as const;

const fr: Record<keyof typeof en, string> = {
  'interpolation.matrix': 'Interpolation des matrices',
  'interpolation.euler': 'Interpolation des angles d’Euler',
  'interpolation.matrixLabel': 'Matrices',
  'interpolation.eulerLabel': 'Angles d’Euler',
  'interpolation.lerp': 'LERP',
  'interpolation.slerp': 'SLERP',
  'interpolation.method': 'Méthode',
  'interpolation.angleFromStart': 'Angle depuis R1',
  'interpolation.speed': 'Vitesse ({unit})',
  'interpolation.perTDeg': '° par unité de t',
  'interpolation.perTRad': 'rad par unité de t',
  'interpolation.atT': 'En t = {t}',
  'interpolation.matrixNote': 'Interpolation des matrices : det M = {det}, max |MᵀM − I| = {error} : pas une rotation.',
  'interpolation.matrixNoteRotation':
    'Interpolation des matrices : det M = {det}, max |MᵀM − I| = {error} : une rotation ici, comme aux extrémités (et tout du long quand elles sont égales).',
  'interpolation.totalTurn': 'Rotation totale',
  'interpolation.undefined': 'non défini',
  'interpolation.jump':
    '{method} : un saut de {jump} entre t = {from} et t = {to}, là où elle n’est pas définie ; la rotation totale compte ce saut.',
  'interpolation.describe':
    'quatre copies de l’objet sur leurs sphères unité à t = {t} : interpolation des matrices (det {det}), interpolation des angles d’Euler {euler}, LERP {lerp}, SLERP {slerp} depuis le départ',
  'interpolation.ends': 'Les deux orientations',
  'interpolation.startIntro':
    'Départ R1 = q1 (les curseurs), arrivée R2 = q2 (à saisir), en angles d’Euler d’une même convention. En t = 0, les quatre objets montrent R1, en t = 1, R2 : faites alors glisser l’un d’eux pour modifier cette orientation.',
  'interpolation.to': 'Arrivée R2 (α, β, γ)',
  'interpolation.canonicalFrom':
    'R1 = {typed} : les angles tels que saisis. Dans les plages des curseurs, la même orientation s’écrit {canonical} ; l’interpolation des angles d’Euler part des angles saisis.',
  'interpolation.canonicalTo':
    'R2 = {typed} : les angles tels que saisis. Dans les plages des curseurs, la même orientation s’écrit {canonical} ; l’interpolation des angles d’Euler arrive aux angles saisis.',
  'interpolation.presets': 'Exemples',
  'interpolation.presetLecture': 'La comparaison du cours',
  'interpolation.presetGimbal': 'Près du blocage de cardan',
  'interpolation.presetOpposite': 'Quaternions presque opposés',
  'interpolation.presetIdentical': 'Extrémités identiques',
  'interpolation.play': 'Lancer l’animation',
  'interpolation.plots': 'En fonction de t, de 0 à 1',
  'interpolation.plotsIntro':
    'La ligne verticale marque le t actuel ; survolez une courbe pour lire n’importe quel t. L’angle depuis R1 est celui de la rotation R1ᵀR(t), entre 0° et 180° : un chemin de plus d’un demi-tour redescend.',
  'interpolation.lectureSlip':
    'La diapositive du cours écrit t R1 + (1 − t) R2, qui part de R2 : le même segment parcouru à l’envers. Dans les deux cas, l’objet rétrécit et se cisaille en chemin.',
  'interpolation.speedPlot': 'Vitesse angulaire de l’objet',
  'interpolation.anglePlot': 'Angle depuis le départ R1',
  'interpolation.matrixPlot': 'Interpolation des matrices : distance à une rotation',
  'interpolation.matrixPlotY': 'det, max |MᵀM − I|',
  'interpolation.orthogonality': 'max |MᵀM − I|',
  'interpolation.detSeries': 'det M(t)',
  'interpolation.shortestHeading': 'Plus court chemin : q2 ou −q2',
  'interpolation.shortest': 'Plus court chemin (si q1 · q2 < 0, prendre −q2)',
  'interpolation.dot': 'q1 · q2 = {dot}, avec q1 = {q1}, q2 = {q2}',
  'interpolation.bothWays':
    'q1 · q2 < 0 : les deux chemins de R1 à R2 sont q1 → q2, une rotation de {long} (360° − θ), et q1 → −q2, une rotation de θ = {theta}.',
  'interpolation.oneWay': 'q1 · q2 ≥ 0 : q1 → q2 est déjà le plus court chemin, θ = {theta} ; le test ne change rien.',
  'interpolation.takesShort':
    'Coché : LERP et SLERP prennent −q2 et tournent de θ = {theta}. Le trait gris pointillé dans la vue SLERP est le long chemin, {long}.',
  'interpolation.takesLong':
    'Non coché : LERP et SLERP prennent le long chemin, q1 → q2, une rotation de {long}. Le trait gris pointillé dans la vue SLERP est le plus court, θ = {theta}.',
  'interpolation.codeLabel': 'L’algorithme du cours',
  'interpolation.minusQ':
    '−q2 est la même rotation que q2 (axe −n, angle 360° − θ), mais pas la matrice −R2 : c’est un autre chemin dans l’espace 4D des quaternions.',
  'interpolation.minusDet': 'det(−R2) = {det} : −R2 est une réflexion, pas une rotation.',
  'interpolation.notAffected':
    'L’interpolation des angles d’Euler et celle des matrices n’utilisent pas de quaternion : le test ne les change pas.',
  'interpolation.slerpHeading': 'SLERP en chiffres, et sur la variété',
  'interpolation.slerpNote':
    'Ω = {omega} est l’angle entre les quaternions dans l’espace 4D ; l’objet tourne de 2Ω = {twice}, à vitesse constante.',
  'interpolation.omegaZero':
    'Ω = 0 : les deux extrémités sont identiques, sin Ω = 0, et SLERP vaut q1 pour tout t (les poids tendent vers 1 − t et t).',
  'interpolation.manifoldIntro':
    'L’interpolation du cours sur la variété des rotations, calculée par axe-angle (log R1ᵀR2 est la rotation (n, θ) qui mène de R1 à R2) :',
  'interpolation.manifoldSame': 'Son plus grand écart à la matrice de SLERP pour ce t : {difference}. C’est SLERP.',
  'interpolation.manifoldHalfTurn':
    'Son plus grand écart à la matrice de SLERP pour ce t : {difference}. Ici θ = 180° : les deux chemins sont aussi courts, et log tourne autour de l’axe opposé à celui de SLERP (mêmes extrémités, autre chemin).',
  'interpolation.manifoldShort':
    'Son plus grand écart à la matrice de SLERP par le plus court chemin pour ce t : {difference} (log prend le plus court chemin ; le SLERP ci-dessus prend le long).',
  'interpolation.numbers': 'Les valeurs en t',
  'interpolation.numbersIntro':
    'En t = {t}, l’orientation donnée par chaque méthode : la matrice interpolée telle quelle, le quaternion (x, y, z, w) des trois autres.',
  'interpolation.matrixNumbers':
    'det M = {det} ; max |MᵀM − I| = {error} ; le point suivi est à {length} du centre (1 sur la sphère). Son angle et sa vitesse sont ceux de sa rotation polaire (non définis là où det = 0).',
  'interpolation.eulerAngles': 'Angles (α, β, γ) en t : {angles}',
  // plusieurs clés (issue 25, partie 2)
  'interpolation.keysHeading': 'Plusieurs clés',
  'interpolation.keysIntro':
    'Un animateur a plus de deux orientations. Donnez de 2 à 8 clés en angles d’Euler de la convention ci-dessus, en degrés, écrites comme dans l’URL (α,β,γ; α,β,γ; …, avec un point décimal) : t va alors de 0 à n − 1, la clé i étant en t = i. SLERP par morceaux va de clé en clé par le plus court chemin (le quaternion de chaque clé pris du même signe que celui de la précédente) ; SQUAD (Shoemake 1987) courbe le chemin entre les clés pour que la vitesse angulaire n’y saute pas.',
  'interpolation.keysField': 'Clés (α,β,γ; α,β,γ; …) en degrés',
  'interpolation.keysHint': 'Par exemple 0,0,0; 0,0,90; 60,0,90. Validez avec Entrée.',
  'interpolation.keysReason':
    'il faut de {min} à {max} triplets α,β,γ séparés par « ; » (ou, sans « ; », de {minNumbers} à {maxNumbers} nombres pris trois par trois), chaque angle étant un nombre entre −10000 et 10000',
  'interpolation.keysExample': 'Quatre clés',
  'interpolation.keysRange':
    'Avec {n} clés, t va de 0 à {max}. Un t hors de {interval} est refusé, avec un message : pas d’extrapolation au-delà de la première et de la dernière clé.',
  'interpolation.keySlerp': 'SLERP par morceaux',
  'interpolation.squad': 'SQUAD',
  'interpolation.keysAt': 'En t = {t} : segment de la clé {from} à la clé {to}',
  'interpolation.keysJump':
    'La vitesse angulaire de SLERP par morceaux saute à la clé {key} : {before} avant, {after} après (un saut de {jump}).',
  'interpolation.keysNoJump':
    'La vitesse angulaire de SLERP par morceaux ne saute à aucune clé : de part et d’autre de chaque clé, ses vitesses coïncident au chiffre affiché près (elles diffèrent de moins de {tolerance}).',
  'interpolation.squadSmooth':
    'La vitesse angulaire de SQUAD est continue à chaque clé : juste avant et juste après une clé, ses valeurs diffèrent d’au plus {change}, une erreur due au calcul numérique.',
  'interpolation.squadNotSmooth':
    'Juste avant et juste après une clé, les vitesses de SQUAD diffèrent ici jusqu’à {change}, soit plus que {tolerance}.',
  'interpolation.keysApart': 'En t = {t}, SQUAD est à {angle} de SLERP par morceaux ; les deux passent par chaque clé.',
  'interpolation.keysSpeedPlot': 'Vitesse angulaire à travers les clés',
  'interpolation.keysPlotIntro':
    'Sur chaque segment, SLERP par morceaux tourne à vitesse constante ; cette vitesse change à une clé où les segments tournent d’angles différents. Celle de SQUAD varie sans saut (sa courbe peut toutefois faire un angle à une clé).',
  'interpolation.keysPlay': 'Lancer les deux',
  'interpolation.keysPlots': 'En fonction de t, de 0 à {max}',
  'interpolation.keysDescribe':
    'deux copies de l’objet en t = {t} : SLERP par morceaux et SQUAD à travers {n} clés, à {apart} l’une de l’autre, avec leurs chemins et les clés',
};

// the S³ inset (issue 25), in a block of its own
const s3En = {
  'interpolation.s3Heading': 'S³: the two keys as points, the paths as arcs',
  'interpolation.s3Intro':
    'Unit quaternions are the points of the sphere S³ in four dimensions, drawn here by the stereographic projection from −1, p(q) = (x, y, z)/(1 + w): the identity 1 at the origin, the half turns on the unit sphere, −q at −p/|p|². SLERP follows the great circle through q1 and q2, which also holds −q1 and −q2: the short way and the long way are its two arcs from q1. LERP’s combination (1 − t) q1 + t q2, before it is normalized, runs along the chord, a segment inside the ball of ℝ⁴; p is the central projection from −1 onto w = 0, so the chord’s image is straight. Normalizing pushes each point of the chord out to the great circle along its ray from the origin of ℝ⁴, drawn as a line from 1: LERP’s point at t is on SLERP’s arc, but elsewhere than SLERP’s at the same t, except at t = 0, ½ and 1.',
  'interpolation.s3Points': 'p(q1) = {p1}; p(q2) = {p2}; p(−q2) = {minus}',
  'interpolation.s3NoPoint': 'none (q = −1)',
  'interpolation.s3NearerQ2':
    'q1 · q2 = {dot} ≥ 0: q2 is the nearer to q1 of q2 and −q2 (‖q1 − q2‖ = {chordQ2}, ‖q1 + q2‖ = {chordMinus}), so `if dot < 0` keeps q2: the short arc (blue) ends at q2, the long one (grey) at −q2.',
  'interpolation.s3NearerMinus':
    'q1 · q2 = {dot} < 0: −q2 is the nearer to q1 of q2 and −q2 (‖q1 + q2‖ = {chordMinus}, ‖q1 − q2‖ = {chordQ2}), so `if dot < 0` takes −q2: the short arc (blue) ends at −q2, the long one (grey) at q2.',
  'interpolation.s3Same':
    'q1 · q2 = {dot}: q2 = ±q1, one rotation; both are on every great circle through q1, and there is no path to draw.',
  'interpolation.s3AtT':
    'At t = {t}: p(SLERP) = {slerp}; p(LERP) = {lerp}; the chord’s point p((1 − t) q1 + t q2) = {chord}',
  'interpolation.s3ChordLabel': 'chord(t)',
  'interpolation.s3SamePoint': 'At t = {t}, LERP’s point is SLERP’s (‖LERP − SLERP‖ ≤ 10⁻⁹ in ℝ⁴).',
  'interpolation.s3OtherPoint':
    'LERP’s point is on SLERP’s circle, but not at SLERP’s point: ‖LERP − SLERP‖ = {gap} in ℝ⁴ (they meet at t = 0, ½ and 1).',
  'interpolation.s3Legend':
    'Drawn: the great circle (pale), SLERP’s short arc (blue) and long arc (grey), LERP’s chord before normalizing (green, straight), q1, q2 and −q2, and at t: SLERP’s point, LERP’s point (on the circle) and the chord’s point it comes from. The two keys are q1 and q2, the start and the end.',
  'interpolation.s3Describe':
    'the stereographic projection of S³ from −1: q1 at {p1}, q2 at {p2}, −q2 at {minus}, the great circle through them, LERP’s chord before normalizing (straight), and the points of SLERP, LERP and the chord at t',
} as const;

const s3Fr: Record<keyof typeof s3En, string> = {
  'interpolation.s3Heading': 'S³ : les deux clés comme points, les chemins comme arcs',
  'interpolation.s3Intro':
    'Les quaternions unitaires sont les points de la sphère S³, en dimension 4, dessinés ici par la projection stéréographique depuis −1, p(q) = (x, y, z)/(1 + w) : l’identité 1 à l’origine, les demi-tours sur la sphère unité, −q en −p/|p|². SLERP suit le grand cercle qui passe par q1 et q2, et aussi par −q1 et −q2 : le chemin court et le chemin long en sont les deux arcs depuis q1. La combinaison de LERP, (1 − t) q1 + t q2, avant normalisation, parcourt la corde, un segment intérieur à la boule de ℝ⁴ ; p est la projection centrale depuis −1 sur l’hyperplan w = 0, si bien que l’image de la corde est droite. La normalisation repousse chaque point de la corde jusqu’au grand cercle, le long de son rayon issu de l’origine de ℝ⁴, dessiné comme une demi-droite partant de 1 : le point de LERP en t est sur l’arc de SLERP, mais ailleurs que celui de SLERP au même t, sauf en t = 0, ½ et 1.',
  'interpolation.s3Points': 'p(q1) = {p1} ; p(q2) = {p2} ; p(−q2) = {minus}',
  'interpolation.s3NoPoint': 'aucun (q = −1)',
  'interpolation.s3NearerQ2':
    'q1 · q2 = {dot} ≥ 0 : de q2 et −q2, c’est q2 le plus proche de q1 (‖q1 − q2‖ = {chordQ2}, ‖q1 + q2‖ = {chordMinus}), donc `if dot < 0` garde q2 : l’arc court (bleu) finit en q2, le long (gris) en −q2.',
  'interpolation.s3NearerMinus':
    'q1 · q2 = {dot} < 0 : de q2 et −q2, c’est −q2 le plus proche de q1 (‖q1 + q2‖ = {chordMinus}, ‖q1 − q2‖ = {chordQ2}), donc `if dot < 0` prend −q2 : l’arc court (bleu) finit en −q2, le long (gris) en q2.',
  'interpolation.s3Same':
    'q1 · q2 = {dot} : q2 = ±q1, une seule rotation ; tous deux sont sur chaque grand cercle passant par q1, et il n’y a pas de chemin à dessiner.',
  'interpolation.s3AtT':
    'En t = {t} : p(SLERP) = {slerp} ; p(LERP) = {lerp} ; le point de la corde p((1 − t) q1 + t q2) = {chord}',
  'interpolation.s3ChordLabel': 'corde(t)',
  'interpolation.s3SamePoint': 'En t = {t}, le point de LERP est celui de SLERP (‖LERP − SLERP‖ ≤ 10⁻⁹ dans ℝ⁴).',
  'interpolation.s3OtherPoint':
    'Le point de LERP est sur le cercle de SLERP, mais pas au point de SLERP : ‖LERP − SLERP‖ = {gap} dans ℝ⁴ (ils se rejoignent en t = 0, ½ et 1).',
  'interpolation.s3Legend':
    'Dessinés : le grand cercle (pâle), l’arc court de SLERP (bleu) et son arc long (gris), la corde de LERP avant normalisation (vert, droite), q1, q2 et −q2, et en t : le point de SLERP, celui de LERP (sur le cercle) et le point de la corde dont il provient. Les deux clés sont q1 et q2, le départ et l’arrivée.',
  'interpolation.s3Describe':
    'la projection stéréographique de S³ depuis −1 : q1 en {p1}, q2 en {p2}, −q2 en {minus}, le grand cercle qui les porte, la corde de LERP avant normalisation (droite), et les points de SLERP, de LERP et de la corde en t',
};

export const messages: PageCatalog = { en: { ...en, ...s3En }, fr: { ...fr, ...s3Fr } };

// its keys join the site's MessageKey (src/i18n): every t(key) is type-checked
declare module '../../i18n' {
  interface PageMessages extends Record<keyof typeof en | keyof typeof s3En, string> {}
}
