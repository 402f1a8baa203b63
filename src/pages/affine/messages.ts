/** The affine page's own strings, bundled with this page only (the site's shared ones are in src/i18n). */
import type { PageCatalog } from '../../i18n';

const en = {
  'affine.reasonProjective': 'its last row is ({row}), not (0, 0, 0, 1): a projective matrix, not an affine one',
  'affine.projective':
    'The last row is ({row}), not (0, 0, 0, 1): this matrix is projective (it would divide by w), not affine. The key was kept.',
  'affine.key': 'Key frame M{sub}',
  'affine.builder':
    'M{sub} = T(p{sub}) · R(α{sub}, β{sub}, γ{sub}) · K{sub}: R of the intrinsic XYZ convention, K upper triangular (scales on its diagonal, shears above it). Every 4×4 affine matrix is one of these.',
  'affine.translation': 'Translation p{sub}',
  'affine.scale': 'Diagonal of K{sub} (kxx, kyy, kzz)',
  'affine.shear': 'Shears of K{sub} (kxy, kxz, kyz)',
  'affine.matrix': 'M{sub} as a 4×4 matrix',
  'affine.typeMatrix': 'Type or paste M{sub} as a 4×4 matrix',
  'affine.elementsHint':
    'From three.js: paste matrix.elements (16 numbers column by column) into any row; text naming .elements is read as columns, a bare list of 16 as rows: “Read them as columns” flips it.',
  'affine.play': 'Play the four motions',
  'affine.methods': 'The four ways from M₁ to M₂ at t',
  'affine.naive': 'naive lerp',
  'affine.steps': 'the 7 steps',
  'affine.rigid': 'rigid only',
  'affine.naiveWhat':
    '(1 − t) M₁ + t M₂, entry by entry: the rotation is averaged too, so the body flattens and shears on the way.',
  'affine.stepsWhat': 'The lecture’s algorithm: p and D lerped, R by SLERP of the polar rotations.',
  'affine.rigidWhat':
    'p(t) and SLERP only: the scale and shear of the keys are dropped, so it misses both keys when they have any.',
  'affine.matrixAt': 'M(t): {method}',
  'affine.verdictInside': 'The naive lerp has det = {det}: the body is flat or inside out (a reflection) at this t.',
  'affine.verdictFlat': 'The naive lerp has det = {det}: the body is almost flat at this t.',
  'affine.describe':
    'four lanes side by side: naive lerp, the seven steps, rigid only, screw (with its axis and the origin’s two paths); at t = {t} the naive lerp has det {naive}, the seven steps {steps}',
  'affine.stepsHeading': 'The 7 steps, live',
  'affine.stepsIntro': 'The lecture’s algorithm with the values of your M₁, M₂ and t.',
  'affine.step1': '1. Extract the translations p₁, p₂.',
  'affine.step2': '2. Polar decompositions M₁ = R₁ D₁, M₂ = R₂ D₂ of the 3×3 parts.',
  'affine.step3': '3. Linear interpolation of the position and of the scale/shear.',
  'affine.step4':
    '4. Quaternions q₁, q₂ of R₁, R₂: the slide’s shortcut, next to the robust conversion (quat.fromMat3).',
  'affine.step5': '5. q(t) = SLERP(q₁, q₂, t).',
  'affine.step6': '6. Back to a matrix: q(t) → R(t).',
  'affine.step7': '7. The final matrix: R(t) D(t) with the translation p(t).',
  'affine.shortcutKey': 'R{sub}: trace {trace}, r = {r}, shortcut q = {q}, off the robust one by {error}.',
  'affine.shortcutFailsKey':
    'R{sub}: trace {trace}, 1 + trace ≤ 0: r = 0, the shortcut divides by zero (the angle is 180°).',
  'affine.shortcutNear180':
    'The shortcut weakens as the trace goes to −1 (angle → 180°): here the angle is {angle} and r = {r}, so whatever rounding the three differences carry is divided by 2r, magnified {gain}× (for this key it ends {error} off). quat.fromMat3 divides by the largest of 1 + trace, 1 + 2Mxx − trace, … instead.',
  'affine.slerpKept': 'q₁ · q₂ = {dot} ≥ 0: q₂ is kept, SLERP takes the short way.',
  'affine.slerpFlipped':
    'q₁ · q₂ = {dot} < 0: SLERP uses −q₂ (the same rotation) to take the short way, as the lecture’s “if dot(q1, q2) < 0, q2 = −q2”.',
  'affine.checkInterpolate':
    'Checked against mat4.interpolateAffine, the app’s own function: largest difference {error}.',
  'affine.polarHeading': 'Polar decomposition, two ways',
  'affine.decompose': 'Decompose',
  'affine.svdHeading': 'By the SVD: M = W Σ Vᵀ, R = W Vᵀ, D = V Σ Vᵀ',
  'affine.svdIntro': 'The 3×3 part of {key}, det = {det}:',
  'affine.polarPositive':
    'det M > 0: W Vᵀ is a rotation and is R; D = V Σ Vᵀ is symmetric positive definite, eigenvalues {eigen}.',
  'affine.polarNegative':
    'det M < 0: W Vᵀ has det {detO}, a reflection, not a rotation. The app’s convention: flip W’s column of the smallest σ, so that R is the rotation nearest M and D absorbs the reflection (eigenvalues {eigen}).',
  'affine.polarNegativeTie':
    'det M < 0: W Vᵀ has det {detO}, a reflection, not a rotation. The app’s convention: flip W’s column of the smallest σ, so that R is a rotation nearest M and D absorbs the reflection (eigenvalues {eigen}). Here the smallest σ is not alone (σ = {sigma}): infinitely many rotations are equally near M, so R is not unique; each has its own D with M = R D.',
  'affine.polarAgrees': 'The app’s mat3.polar gives the same R to {agree}.',
  'affine.polarDiffers': 'The app’s mat3.polar gives another R ({agree} away); both give M = R D.',
  'affine.polarRank2':
    'M is singular, of rank 2 (σ₃ = 0 to the rounding): the SVD still gives R (W’s last column completes the basis, with the sign that makes det R = 1) and D = V Σ Vᵀ, eigenvalues {eigen}.',
  'affine.polarRank1':
    'M has rank 1 (σ₂ = σ₃ = 0 to the rounding): the SVD still gives a rotation R (W’s last two columns complete the basis, with det R = 1) and D = V Σ Vᵀ, eigenvalues {eigen}.',
  'affine.polarRank0': 'M = 0: its three σ are 0, and D = 0.',
  'affine.polarNegativeWarning':
    'A negative determinant is a mirror: no rotation times a positive D can give it, so one of R and D must hold the reflection. Here D does.',
  'affine.polarRank2Warning':
    'A singular M flattens space onto a plane. D = √(MᵀM) is unique all the same, and so is R: on the plane of v₁, v₂ it is fixed by R vᵢ = M vᵢ / σᵢ, and det R = 1 decides where the flattened direction v₃ goes.',
  'affine.polarRank1Warning':
    'M flattens space onto a line: D = √(MᵀM) is unique, R is not. Turn this R by any angle about that line (W’s first column) and M = R D still holds.',
  'affine.polarRank0Warning': 'M = 0 flattens space to a point: D = 0, and every rotation R gives M = R D.',
  'affine.iteration': 'iteration',
  'affine.iterations': 'iterations',
  'affine.iterHeading': 'By the iteration R₀ = M, Rᵢ₊₁ = ½ (Rᵢ + Rᵢ⁻ᵀ)',
  'affine.iterIntro':
    'The lecture’s iteration on {key}, read from the table below (the error is ‖Rᵢ − W Vᵀ‖): {phases}.',
  'affine.iterThen': '; then ',
  'affine.iterStep': 'step {n}',
  'affine.iterSteps': 'steps {from}–{to}',
  'affine.phaseGrows': '{steps}: the error is multiplied by {factor}',
  'affine.phaseEach': ' at each step',
  'affine.phaseSlower': '{steps}: it shrinks, by less than half{each}',
  'affine.phaseHalves': '{steps}: it is roughly halved{each}',
  'affine.phaseFaster': '{steps}: it shrinks by more than half{each}',
  'affine.phaseSquares': '{steps}: it is about squared{each} (quadratic convergence)',
  'affine.phaseRounding': '{steps}: it stays at the rounding level (at most {rounding})',
  'affine.iterCaption': 'Each iterate: distance to its limit W Vᵀ and to being orthogonal (largest entry)',
  'affine.iterToLimit': '‖Rᵢ − W Vᵀ‖',
  'affine.iterOrthogonality': '‖RᵢᵀRᵢ − I‖',
  'affine.iterPositive': 'Converged in {count} {iterations} to R (det {det}), the same as the SVD’s.',
  'affine.iterNegative':
    'Converged in {count} {iterations} to W Vᵀ, det {det}: the plain iteration cannot leave the orthogonal matrices of M’s sign, so with det M < 0 it ends at a reflection. The app’s R (a rotation) is the SVD’s, with D taking the reflection.',
  'affine.iterNotConverged':
    'After {count} {iterations} the error is still {error}: the iteration has not reached W Vᵀ yet.',
  'affine.iterCannot':
    '{key} is singular: R₀⁻ᵀ does not exist, so the iteration cannot start. The SVD above still gives R.',
  'affine.iterRefused':
    '{key} is nearly singular: |det| is below 10⁻¹⁴ times the product of its rows’ lengths, where R₀⁻ᵀ has lost its digits, so the iteration does not start. The SVD above still gives R.',
  'affine.detHeading': 'det over t',
  'affine.detPlot': 'det M(t) for each method',
  'affine.detCrosses':
    'The naive lerp’s det goes down to {min} and crosses 0: on the way the body is flattened, then turned inside out.',
  'affine.detTouches':
    'The naive lerp’s det touches 0 at t = {tZero}: the body is flat there for an instant, then opens out again (it never turns inside out).',
  'affine.detPositive':
    'The naive lerp’s det stays above 0 here (least {min}, at t = {t}); for two rotations 180° apart it reaches 0 half-way.',
  'affine.detNaiveConstant': 'The naive lerp’s det stays at {start} all the way.',
  'affine.detNaiveSignCrosses':
    'A key has det ≤ 0: the naive lerp’s det goes from {start} at t = 0 to {end} at t = 1 and crosses 0 on the way (the body goes through flat and turns over).',
  'affine.detNaiveSignTouches':
    'A key has det ≤ 0: the naive lerp’s det goes from {start} at t = 0 to {end} at t = 1, reaching 0 at t = {tZero} without changing sign.',
  'affine.detNaiveSignStays':
    'A key has det ≤ 0: the naive lerp’s det goes from {start} at t = 0 to {end} at t = 1 without reaching 0.',
  'affine.detStepsRises':
    'The 7 steps lerp D: their det never falls below the smaller of the keys’ ({low}), since det D(t)^⅓ is concave on positive definite matrices, but it may rise above both: here up to {high}.',
  'affine.detStepsBetween':
    'The 7 steps lerp D: their det never falls below the smaller of the keys’ ({low}), since det D(t)^⅓ is concave on positive definite matrices; here it does not rise above the larger ({high}) either.',
  'affine.detStepsConstant': 'The 7 steps lerp D: here their det stays at {start}.',
  'affine.detStepsSignCrosses':
    'A key has det ≤ 0, which D takes: the 7 steps’ det goes from {start} at t = 0 to {end} at t = 1 and crosses 0 on the way.',
  'affine.detStepsSignTouches':
    'A key has det ≤ 0, which D takes: the 7 steps’ det goes from {start} at t = 0 to {end} at t = 1, reaching 0 at t = {tZero} without changing sign.',
  'affine.detStepsSignStays':
    'A key has det ≤ 0, which D takes: the 7 steps’ det goes from {start} at t = 0 to {end} at t = 1 without reaching 0.',
  'affine.detRigid': 'Rigid only and the screw stay at 1.',
  'affine.orderHeading': 'Order of operations',
  'affine.order':
    'Read from right to left: D(t) first (scale and shear in the body’s own axes), then R(t) turns about the origin, and T(p(t)) moves last. Put the translation first and the rotation would swing it about the origin.',
  'affine.orderLink': 'TR against RT, rotation about a point and three.js’s order:',
  'affine.transformsLink': 'the transforms page',
  // part 3 of issue 25: the screw (mat4.screwOf)
  'affine.screw': 'screw',
  'affine.screwWhat':
    'The same rigid parts as rigid only, by one turn about an axis and a slide along it (Chasles; dual-quaternion ScLERP): every point on a helix.',
  'affine.screwHeading': 'Screw motion: the axis of M₂ M₁⁻¹',
  'affine.screwIntro':
    'The rigid parts Gᵢ = [Rᵢ, pᵢ] of the keys (polar rotation, translation). Their relative motion Δ = G₂ G₁⁻¹, in the world’s frame (G₂ = Δ G₁), is by Chasles’ theorem a turn by θ about one line and a slide d along it; at t the screw has done θt and dt.',
  'affine.screwDirection': 'axis direction n',
  'affine.screwPoint': 'point c of the axis (nearest the origin)',
  'affine.screwAngle': 'angle θ',
  'affine.screwSlide': 'slide along the axis d',
  'affine.screwPitch': 'pitch d/θ (per radian)',
  'affine.screwNone': 'none',
  'affine.screwInfinite': 'infinite',
  'affine.screwOrigin': 'The origin at t = {t}',
  'affine.screwByScrew': 'by the screw',
  'affine.screwByRigid': 'by rigid only',
  'affine.screwIdentity': 'No motion: the keys’ rigid parts are the same, so there is no axis.',
  'affine.screwTranslation':
    'Pure translation: the rotations are the same (θ = 0), so there is no axis; the slide is {d} along n, the pitch infinite, and the screw is rigid only.',
  'affine.screwTurn':
    'Pitch 0: a pure turn of {angle} about the axis, no slide along it; every point moves on an arc of a circle.',
  'affine.screwScrew':
    'A turn of {angle} about the axis and a slide of {d} along it: every point moves on a helix of pitch {pitch} per radian.',
  'affine.screwPathsCoincide':
    'The origin’s two paths coincide: M₁’s origin is on the axis, or there is no axis, so the screw’s path is rigid only’s straight segment.',
  'affine.screwPathsDiffer':
    'The origin’s two paths have the same ends but differ: the screw’s goes round the axis at the distance {radius}, rigid only’s is the straight segment from p₁ to p₂.',
  'affine.screwHalfTurn':
    'θ = 180°: turning either way about the axis is as short (q₁ · q₂ = 0); the screw turns the way SLERP does, towards q₂ as given.',
  'affine.screwRigidOnly':
    'The keys have scale or shear (D ≠ I): the screw, like rigid only, moves their rigid parts R, p only, and misses the keys’ shapes.',
  'affine.screwRigidOnlyPolar':
    'The keys’ D ≠ I (scale, shear, a mirror’s reflection or a flattening): the screw, like rigid only, moves their polar rigid parts R, p only, and misses the keys’ shapes, mirror included.',
  'affine.screwDrawn':
    'In the screw’s lane: its axis (the line named “screw axis”), the origin’s path by the screw (in purple) and by rigid only (straight, in gold).',
  'affine.screwAxisLabel': 'screw axis',
  'affine.screwMirror':
    'With a mirror (det < 0): {keys}. No rigid motion follows a mirror: the screw interpolates the rigid parts mat3.polar gives, R with det +1, the reflection left in D.',
  'affine.screwFlat':
    'Flat (det = 0): {keys}. No rigid motion follows a flattening: the screw interpolates the rigid parts mat3.polar gives, R with det +1, the flattening left in D.',
  'affine.screwPolarUnique': 'The polar R is the only one here (see the polar card).',
  'affine.screwPolarNotUnique':
    'The polar R is not unique here (see the polar card): another choice would give another screw.',
  'affine.screwIdentityPolar':
    'No motion between the rigid parts: the keys’ polar rotations and translations are the same, so there is no axis.',
  'affine.screwTranslationPolar':
    'Pure translation: the keys’ polar rotations are the same (θ = 0), so there is no axis; the slide is {d} along n, the pitch infinite, and the screw is rigid only.',
  'affine.keysAnd': '{a} and {b}',
} as const;

const fr: Record<keyof typeof en, string> = {
  'affine.reasonProjective':
    'sa dernière ligne est ({row}) et non (0, 0, 0, 1) : c’est une matrice projective, pas affine',
  'affine.projective':
    'La dernière ligne est ({row}) et non (0 ; 0 ; 0 ; 1) : cette matrice est projective (elle diviserait par w), pas affine. L’image clé est conservée.',
  'affine.key': 'Image clé M{sub}',
  'affine.builder':
    'M{sub} = T(p{sub}) · R(α{sub}, β{sub}, γ{sub}) · K{sub} : R dans la convention XYZ intrinsèque, K triangulaire supérieure (facteurs d’échelle sur sa diagonale, cisaillements au-dessus). Toute matrice affine 4×4 s’écrit ainsi.',
  'affine.translation': 'Translation p{sub}',
  'affine.scale': 'Diagonale de K{sub} (kxx ; kyy ; kzz)',
  'affine.shear': 'Cisaillements de K{sub} (kxy ; kxz ; kyz)',
  'affine.matrix': 'M{sub} sous forme de matrice 4×4',
  'affine.typeMatrix': 'Saisir ou coller M{sub} sous forme de matrice 4×4',
  'affine.elementsHint':
    'Depuis three.js : collez matrix.elements (16 nombres colonne par colonne) dans une ligne ; un texte qui nomme .elements est lu par colonnes, une simple liste de 16 nombres par lignes : « Les lire comme colonnes » inverse la lecture.',
  'affine.play': 'Lancer les quatre mouvements',
  'affine.methods': 'Les quatre façons d’aller de M₁ à M₂ à l’instant t',
  'affine.naive': 'interpolation naïve',
  'affine.steps': 'les 7 étapes',
  'affine.rigid': 'partie rigide seule',
  'affine.naiveWhat':
    '(1 − t) M₁ + t M₂, coefficient par coefficient : la rotation est moyennée elle aussi, l’objet s’aplatit et se cisaille en chemin.',
  'affine.stepsWhat': 'L’algorithme du cours : p et D interpolés linéairement, R par SLERP des rotations polaires.',
  'affine.rigidWhat':
    'p(t) et SLERP seulement : l’échelle et le cisaillement des images clés sont perdus, le mouvement ne passe donc plus par les images clés dès qu’elles en ont.',
  'affine.matrixAt': 'M(t) pour {method}',
  'affine.verdictInside':
    'L’interpolation naïve a det = {det} : l’objet est aplati ou retourné (une réflexion) à cet instant.',
  'affine.verdictFlat': 'L’interpolation naïve a det = {det} : l’objet est presque aplati à cet instant.',
  'affine.describe':
    'quatre vues côte à côte : interpolation naïve, les sept étapes, partie rigide seule, vissage (avec son axe et les deux chemins de l’origine) ; à t = {t}, l’interpolation naïve a det {naive}, les sept étapes {steps}',
  'affine.stepsHeading': 'Les 7 étapes, sur vos valeurs',
  'affine.stepsIntro': 'L’algorithme du cours, avec les valeurs de vos M₁, M₂ et t.',
  'affine.step1': '1. Extraire les translations p₁, p₂.',
  'affine.step2': '2. Décompositions polaires M₁ = R₁ D₁, M₂ = R₂ D₂ des parties 3×3.',
  'affine.step3': '3. Interpoler linéairement la position, puis l’échelle et le cisaillement (D).',
  'affine.step4':
    '4. Quaternions q₁, q₂ de R₁, R₂ : le raccourci de la diapositive, à côté de la conversion robuste (quat.fromMat3).',
  'affine.step5': '5. q(t) = SLERP(q₁, q₂, t).',
  'affine.step6': '6. Reconvertir en matrice : q(t) → R(t).',
  'affine.step7': '7. La matrice finale : R(t) D(t) avec la translation p(t).',
  'affine.shortcutKey': 'R{sub} : trace {trace}, r = {r}, q par le raccourci = {q}, à {error} du q robuste.',
  'affine.shortcutFailsKey':
    'R{sub} : trace {trace}, 1 + trace ≤ 0 : r = 0, le raccourci divise par zéro (l’angle vaut 180°).',
  'affine.shortcutNear180':
    'Le raccourci se dégrade quand la trace tend vers −1 (angle → 180°) : ici l’angle vaut {angle} et r = {r}, l’erreur d’arrondi des trois différences est divisée par 2r, donc multipliée par {gain} (pour cette image clé, l’écart final est de {error}). quat.fromMat3 divise plutôt par le plus grand de 1 + trace, 1 + 2Mxx − trace, …',
  'affine.slerpKept': 'q₁ · q₂ = {dot} ≥ 0 : q₂ est gardé, SLERP prend le chemin court.',
  'affine.slerpFlipped':
    'q₁ · q₂ = {dot} < 0 : SLERP utilise −q₂ (la même rotation) pour prendre le chemin court, comme le « if dot(q1, q2) < 0, q2 = −q2 » du cours.',
  'affine.checkInterpolate':
    'Vérifié avec mat4.interpolateAffine, la fonction de l’application : plus grand écart {error}.',
  'affine.polarHeading': 'Décomposition polaire, de deux façons',
  'affine.decompose': 'Décomposer',
  'affine.svdHeading': 'Par la SVD : M = W Σ Vᵀ, R = W Vᵀ, D = V Σ Vᵀ',
  'affine.svdIntro': 'La partie 3×3 de {key}, det = {det} :',
  'affine.polarPositive':
    'det M > 0 : W Vᵀ est une rotation, c’est R ; D = V Σ Vᵀ est symétrique définie positive, de valeurs propres {eigen}.',
  'affine.polarNegative':
    'det M < 0 : W Vᵀ a pour déterminant {detO}, c’est une réflexion et non une rotation. Convention de l’application : on change le signe de la colonne de W de plus petit σ ; R est alors la rotation la plus proche de M et D absorbe la réflexion (valeurs propres {eigen}).',
  'affine.polarNegativeTie':
    'det M < 0 : W Vᵀ a pour déterminant {detO}, c’est une réflexion et non une rotation. Convention de l’application : on change le signe de la colonne de W de plus petit σ ; R est alors une rotation la plus proche de M et D absorbe la réflexion (valeurs propres {eigen}). Ici le plus petit σ n’est pas seul (σ = {sigma}) : une infinité de rotations sont aussi proches de M, R n’est donc pas unique ; chacune a sa D, avec M = R D.',
  'affine.polarAgrees': 'mat3.polar, dans l’application, donne le même R à {agree} près.',
  'affine.polarDiffers':
    'mat3.polar, dans l’application, donne un autre R, à {agree} de celui-ci ; chacun donne M = R D.',
  'affine.polarRank2':
    'M est singulière, de rang 2 (σ₃ = 0 aux arrondis près) : la SVD donne encore R (la dernière colonne de W complète la base, avec le signe qui donne det R = 1) et D = V Σ Vᵀ, de valeurs propres {eigen}.',
  'affine.polarRank1':
    'M est de rang 1 (σ₂ = σ₃ = 0 aux arrondis près) : la SVD donne encore une rotation R (les deux dernières colonnes de W complètent la base, avec det R = 1) et D = V Σ Vᵀ, de valeurs propres {eigen}.',
  'affine.polarRank0': 'M = 0 : ses trois σ sont nuls, et D = 0.',
  'affine.polarNegativeWarning':
    'Un déterminant négatif est un miroir : aucune rotation multipliée par une D positive ne le donne, il faut que R ou D porte la réflexion. Ici, c’est D.',
  'affine.polarRank2Warning':
    'Une M singulière écrase l’espace sur un plan. D = √(MᵀM) reste unique, et R aussi : sur le plan de v₁, v₂, R est fixée par R vᵢ = M vᵢ / σᵢ, et det R = 1 décide où va la direction écrasée v₃.',
  'affine.polarRank1Warning':
    'M écrase l’espace sur une droite : D = √(MᵀM) est unique, R ne l’est pas. Composez R à gauche avec une rotation d’angle quelconque autour de cette droite (la première colonne de W) : l’égalité M = R D reste vraie.',
  'affine.polarRank0Warning': 'M = 0 écrase l’espace en un point : D = 0, et toute rotation R donne M = R D.',
  'affine.iteration': 'itération',
  'affine.iterations': 'itérations',
  'affine.iterHeading': 'Par l’itération R₀ = M, Rᵢ₊₁ = ½ (Rᵢ + Rᵢ⁻ᵀ)',
  'affine.iterIntro':
    'L’itération du cours sur {key}, d’après le tableau ci-dessous (l’erreur est ‖Rᵢ − W Vᵀ‖) : {phases}.',
  'affine.iterThen': ' ; puis ',
  'affine.iterStep': 'pas {n}',
  'affine.iterSteps': 'pas {from} à {to}',
  'affine.phaseGrows': '{steps} : l’erreur est multipliée par {factor}',
  'affine.phaseEach': ' à chaque pas',
  'affine.phaseSlower': '{steps} : elle diminue, de moins de moitié{each}',
  'affine.phaseHalves': '{steps} : elle est divisée environ par deux{each}',
  'affine.phaseFaster': '{steps} : elle diminue de plus de moitié{each}',
  'affine.phaseSquares': '{steps} : elle est à peu près élevée au carré{each} (convergence quadratique)',
  'affine.phaseRounding': '{steps} : elle reste au niveau des arrondis (au plus {rounding})',
  'affine.iterCaption': 'Chaque itéré : distance à sa limite W Vᵀ et défaut d’orthogonalité (plus grand coefficient)',
  'affine.iterToLimit': '‖Rᵢ − W Vᵀ‖',
  'affine.iterOrthogonality': '‖RᵢᵀRᵢ − I‖',
  'affine.iterPositive': 'Convergence en {count} {iterations} vers R (det {det}), la même que par la SVD.',
  'affine.iterNegative':
    'Convergence en {count} {iterations} vers W Vᵀ, de déterminant {det} : l’itération seule ne quitte pas les matrices orthogonales du signe de det M ; avec det M < 0 elle aboutit donc à une réflexion. Le R de l’application (une rotation) est celui de la SVD, D portant la réflexion.',
  'affine.iterNotConverged':
    'Après {count} {iterations}, l’erreur vaut encore {error} : l’itération n’a pas encore atteint W Vᵀ.',
  'affine.iterCannot':
    '{key} est singulière : R₀⁻ᵀ n’existe pas, l’itération ne peut pas démarrer. La SVD ci-dessus donne quand même R.',
  'affine.iterRefused':
    '{key} est presque singulière : |det| est sous 10⁻¹⁴ fois le produit des longueurs de ses lignes, là où R₀⁻ᵀ a perdu ses chiffres ; l’itération ne démarre donc pas. La SVD ci-dessus donne quand même R.',
  'affine.detHeading': 'Le déterminant en fonction de t',
  'affine.detPlot': 'det M(t) pour chaque méthode',
  'affine.detCrosses':
    'Le déterminant de l’interpolation naïve descend jusqu’à {min} et passe sous 0 : en chemin, l’objet est aplati puis retourné.',
  'affine.detTouches':
    'Le déterminant de l’interpolation naïve touche 0 en t = {tZero} : l’objet y est plat un instant, puis se rouvre (il n’est jamais retourné).',
  'affine.detPositive':
    'Le déterminant de l’interpolation naïve reste ici au-dessus de 0 (au plus bas {min}, en t = {t}) ; pour deux rotations à 180° l’une de l’autre, il s’annule à mi-chemin.',
  'affine.detNaiveConstant': 'Le déterminant de l’interpolation naïve reste égal à {start} tout du long.',
  'affine.detNaiveSignCrosses':
    'Une image clé a det ≤ 0 : le déterminant de l’interpolation naïve va de {start} en t = 0 à {end} en t = 1 et passe par 0 en chemin (l’objet devient plat puis se retourne).',
  'affine.detNaiveSignTouches':
    'Une image clé a det ≤ 0 : le déterminant de l’interpolation naïve va de {start} en t = 0 à {end} en t = 1 ; il atteint 0 en t = {tZero} sans changer de signe.',
  'affine.detNaiveSignStays':
    'Une image clé a det ≤ 0 : le déterminant de l’interpolation naïve va de {start} en t = 0 à {end} en t = 1 sans atteindre 0.',
  'affine.detStepsRises':
    'Les 7 étapes interpolent D : leur déterminant ne descend jamais sous le plus petit de ceux des images clés ({low}), car det D(t)^⅓ est concave sur les matrices définies positives, mais il peut dépasser les deux : ici jusqu’à {high}.',
  'affine.detStepsBetween':
    'Les 7 étapes interpolent D : leur déterminant ne descend jamais sous le plus petit de ceux des images clés ({low}), car det D(t)^⅓ est concave sur les matrices définies positives ; ici, il ne dépasse pas non plus le plus grand ({high}).',
  'affine.detStepsConstant': 'Les 7 étapes interpolent D : ici leur déterminant reste égal à {start}.',
  'affine.detStepsSignCrosses':
    'Une image clé a det ≤ 0, que D reprend : le déterminant des 7 étapes va de {start} en t = 0 à {end} en t = 1 et passe par 0 en chemin.',
  'affine.detStepsSignTouches':
    'Une image clé a det ≤ 0, que D reprend : le déterminant des 7 étapes va de {start} en t = 0 à {end} en t = 1 ; il atteint 0 en t = {tZero} sans changer de signe.',
  'affine.detStepsSignStays':
    'Une image clé a det ≤ 0, que D reprend : le déterminant des 7 étapes va de {start} en t = 0 à {end} en t = 1 sans atteindre 0.',
  'affine.detRigid': 'La partie rigide seule et le vissage gardent det = 1.',
  'affine.orderHeading': 'Ordre des opérations',
  'affine.order':
    'On lit de droite à gauche : d’abord D(t) (échelle et cisaillement dans les axes propres de l’objet), puis R(t) fait tourner autour de l’origine, et T(p(t)) déplace en dernier. Avec la translation d’abord, la rotation la ferait pivoter autour de l’origine.',
  'affine.orderLink': 'TR ou RT, rotation autour d’un point et l’ordre de three.js :',
  'affine.transformsLink': 'la page des transformations',
  // partie 3 de l’issue 25 : le vissage (mat4.screwOf)
  'affine.screw': 'vissage',
  'affine.screwWhat':
    'Les mêmes parties rigides que « partie rigide seule », par une seule rotation autour d’un axe et une translation le long de cet axe (Chasles ; ScLERP des quaternions duaux) : chaque point suit une hélice.',
  'affine.screwHeading': 'Le vissage : l’axe de M₂ M₁⁻¹',
  'affine.screwIntro':
    'Les parties rigides Gᵢ = [Rᵢ, pᵢ] des images clés (rotation polaire, translation). Leur mouvement relatif Δ = G₂ G₁⁻¹, dans le repère du monde (G₂ = Δ G₁), est d’après le théorème de Chasles une rotation d’angle θ autour d’une droite suivie d’une translation d le long de celle-ci ; à l’instant t, le vissage en a fait θt et dt.',
  'affine.screwDirection': 'direction de l’axe n',
  'affine.screwPoint': 'point c de l’axe (le plus proche de l’origine)',
  'affine.screwAngle': 'angle θ',
  'affine.screwSlide': 'translation le long de l’axe d',
  'affine.screwPitch': 'pas d/θ (par radian)',
  'affine.screwNone': 'aucun',
  'affine.screwInfinite': 'infini',
  'affine.screwOrigin': 'L’origine à t = {t}',
  'affine.screwByScrew': 'par le vissage',
  'affine.screwByRigid': 'par la partie rigide seule',
  'affine.screwIdentity': 'Aucun mouvement : les parties rigides des images clés sont les mêmes, il n’y a pas d’axe.',
  'affine.screwTranslation':
    'Translation pure : les rotations sont les mêmes (θ = 0), il n’y a donc pas d’axe ; la translation vaut {d} le long de n, le pas est infini et le vissage est la partie rigide seule.',
  'affine.screwTurn':
    'Pas nul : une rotation pure de {angle} autour de l’axe, sans translation le long de celui-ci ; chaque point décrit un arc de cercle.',
  'affine.screwScrew':
    'Une rotation de {angle} autour de l’axe et une translation de {d} le long de celui-ci : chaque point décrit une hélice de pas {pitch} par radian.',
  'affine.screwPathsCoincide':
    'Les deux chemins de l’origine sont confondus : l’origine de M₁ est sur l’axe, ou il n’y a pas d’axe, donc le chemin du vissage est le segment de la partie rigide seule.',
  'affine.screwPathsDiffer':
    'Les deux chemins de l’origine ont les mêmes extrémités mais diffèrent : celui du vissage tourne autour de l’axe à la distance {radius}, celui de la partie rigide seule est le segment de p₁ à p₂.',
  'affine.screwHalfTurn':
    'θ = 180° : tourner dans un sens ou dans l’autre autour de l’axe est aussi court (q₁ · q₂ = 0) ; le vissage tourne comme SLERP, vers q₂ tel quel.',
  'affine.screwRigidOnly':
    'Les images clés ont une échelle ou un cisaillement (D ≠ I) : le vissage, comme la partie rigide seule, ne déplace que leurs parties rigides R, p et ne reproduit pas leur forme.',
  'affine.screwRigidOnlyPolar':
    'Le D des images clés n’est pas I (échelle, cisaillement, symétrie ou aplatissement) : le vissage, comme la partie rigide seule, ne déplace que leurs parties rigides polaires R, p et ne reproduit pas leur forme, symétrie comprise.',
  'affine.screwDrawn':
    'Dans la vue du vissage : son axe (la droite nommée « axe du vissage »), le chemin de l’origine par le vissage (en violet) et par la partie rigide seule (droit, en doré).',
  'affine.screwAxisLabel': 'axe du vissage',
  'affine.screwMirror':
    'Avec une symétrie (det < 0) : {keys}. Aucun mouvement rigide ne suit une symétrie : le vissage interpole les parties rigides que donne mat3.polar, R de det +1, la symétrie restant dans D.',
  'affine.screwFlat':
    'Sans volume (det = 0) : {keys}. Aucun mouvement rigide ne suit un aplatissement : le vissage interpole les parties rigides que donne mat3.polar, R de det +1, l’aplatissement restant dans D.',
  'affine.screwPolarUnique': 'Le R polaire est ici le seul (voir la carte de la décomposition polaire).',
  'affine.screwPolarNotUnique':
    'Le R polaire n’est pas unique ici (voir la carte de la décomposition polaire) : un autre choix donnerait un autre vissage.',
  'affine.screwIdentityPolar':
    'Aucun mouvement entre les parties rigides : les rotations polaires et les translations des images clés sont les mêmes, il n’y a pas d’axe.',
  'affine.screwTranslationPolar':
    'Translation pure : les rotations polaires des images clés sont les mêmes (θ = 0), il n’y a donc pas d’axe ; la translation vaut {d} le long de n, le pas est infini et le vissage est la partie rigide seule.',
  'affine.keysAnd': '{a} et {b}',
};

export const messages: PageCatalog = { en, fr };

// its keys join the site's MessageKey (src/i18n): every t(key) is type-checked
declare module '../../i18n' {
  interface PageMessages extends Record<keyof typeof en, string> {}
}
