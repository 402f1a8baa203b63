/** The transforms page's own strings, bundled with this page only (the site's shared ones are in src/i18n). */
import type { PageCatalog } from '../../i18n';

const en = {
  'transforms.controls': 'The transformation',
  'transforms.mode': 'What to show',
  'transforms.modeOrder': 'TR vs RT',
  'transforms.modePivot': 'About p₀',
  'transforms.modeBary': 'About the barycenter',
  'transforms.modeInverse': 'Inverse of sR + t',
  'transforms.rotationHint': 'R from its Euler angles: the same R in every mode.',
  'transforms.conventionHint':
    'XYZ (upper case) is intrinsic: each turn is about the body’s own axes, as the turns before left them, and R = Rx Ry Rz. xyz (lower case) is extrinsic: each turn is about the fixed world axes, x first, and R = Rz Ry Rx. So XYZ with (α, β, γ) is zyx with (γ, β, α).',
  'transforms.trans': 'Translation t',
  'transforms.p0': 'Pivot p₀',
  'transforms.s': 'Scale s',
  'transforms.sHint': 's < 0 is allowed: it adds a point reflection (det M = s³ < 0). s = 0 has no inverse.',
  'transforms.scaleZero':
    's = 0 squashes everything onto the point t: M has no inverse (det M = s³ = 0). The last s is kept.',
  'transforms.scaleRange': '|s| must be between {min} and {max}. The last s is kept.',
  'transforms.reasonScaleZero': 's = 0 has no inverse (det M = s³ = 0)',
  'transforms.reasonScaleRange': 'expected |s| between {min} and {max}',
  'transforms.play': 'Play the steps',
  'transforms.reasonOtherMode': 'not used in this mode (only mode={modes})',
  'transforms.codeAsWritten': 'written as the formula reads',
  'transforms.codeAsActing': 'the same M, built in the order its steps act on a point',
  'transforms.codeNoEulerOrder': '{convention}: no three.js Euler order',

  'transforms.stageHeading': 'The steps and M',
  'transforms.stepOf': 'Step {k} of {n}:',
  'transforms.stepDone': 'Done.',
  'transforms.stepR': 'R turns it by {angle} about the origin',
  'transforms.stepRt': 'Rᵀ turns it back by {angle} about the origin',
  'transforms.stepT': 'T moves it by t = {t}',
  'transforms.stepTminus': 'M⁻¹ begins: T(−t) undoes the move',
  'transforms.stepTp0': 'T(p₀) brings p₀ back where it was',
  'transforms.stepTminusp0': 'T(−p₀) brings p₀ to the origin',
  'transforms.stepTbar': 'T(p̄) brings p̄ back where it was',
  'transforms.stepTminusbar': 'T(−p̄) brings p̄ to the origin',
  'transforms.stepS': 'S scales it by s = {s} about the origin',
  'transforms.stepSinv': 'S(1/s) scales it by 1/s = {sInv}: back where it started',
  'transforms.orderRight': 'the right factors act first. In M₁ = TR, {m1}; in M₂ = RT, {m2}.',
  'transforms.orderLeft':
    'then the left factors. In M₁ = TR, {m1}; in M₂ = RT, {m2}: already moved away, the teapot swings along an arc about R’s axis through the origin.',
  'transforms.orderLeftSame': 'then the left factors. In M₁ = TR, {m1}; in M₂ = RT, {m2}. {why}',
  'transforms.done_order':
    'M₁ = TR turned the teapot in place, then moved it by t; M₂ = RT moved it first, then turned it about the origin: it ends at Rt, not at t.',
  'transforms.done_orderSame': 'M₁ = TR and M₂ = RT end at the same place. {why}',
  'transforms.done_pivot': 'The teapot has turned about p₀: p₀ is back where it was, M p₀ = p₀.',
  'transforms.done_barycenter': 'The teapot has turned about its barycenter p̄, which has not moved.',
  'transforms.done_inverse': 'M⁻¹ M = I: the teapot is back where it started.',
  'transforms.describe': 'The teapot moved step by step ({mode}). {step}',
  'transforms.start': 'start',
  'transforms.startInverse': 'start, and M⁻¹M',
  'transforms.boxCentreShort': 'box centre',

  'transforms.orderHeading': 'TR is not RT',
  'transforms.orderHeadingSame': 'Here TR = RT',
  'transforms.orderIntro':
    'The slide: in general a rotation r and a translation t do not commute, r ∘ t ≠ t ∘ r, so M₁ = TR ≠ RT = M₂. Matrices act on coordinates from right to left: in M₁ p = T(R p), R acts first.',
  'transforms.orderCheck':
    'T(t)·R and R·T(t), multiplied out numerically, give these blocks: largest difference {error}.',
  'transforms.orderArc':
    'RT sends the teapot’s origin to Rt = {Rt}, not to t: R turns t by {angle} about its axis n = {axis} (through the origin), so t moves on a circle about that axis, of radius ‖t − (t·n) n‖ = {radius}, the arc the view draws. The chord from t to Rt is ‖Rt − t‖ = {chord}: t − Rt = {diff}.',
  'transforms.orderSame': 'Here TR = RT: {why} Change t or R to see them part.',
  'transforms.orderWhy_zero': 't = 0: there is no move to put before or after the turn, so TR = RT = R.',
  'transforms.orderWhy_identity': 'R = I: there is no turn, so TR = RT = T(t).',
  'transforms.orderWhy_axis':
    't lies on the axis of R, n = {axis}: the turn leaves t where it is, Rt = t, so the teapot moved to t first turns in place there.',
  'transforms.orderWhy_digits':
    'Rt = t to {digits} decimals: R moves t by only {chord}, so TR = RT at every digit printed.',
  'transforms.orderRightToLeft':
    'Rotation is always about an axis through the origin: in TR the teapot is still at the origin when R acts, so it turns in place; in RT it has already been moved to t, so it swings round that axis, unless t lies on it. The dashed lines join the origin to where each turn starts and ends.',

  'transforms.pivotHeading': 'Rotation about a point p₀',
  'transforms.pivotIntro':
    'Rotation is always about the origin. To turn about a point p₀: bring p₀ to the origin, turn, then bring it back: three steps, read from right to left.',
  'transforms.fixedCheck':
    'Check: M {p} = {Mp} = {p} (largest difference {error}); the three factors multiplied out against the block form: {product}.',
  'transforms.pivotAlone':
    'R alone turns about the origin: it would carry p₀ along the dashed arc to R p₀ = {Rp}, {moved} away.',
  'transforms.pivotFixed_zero':
    'p₀ = 0: the pivot is the origin, so R p₀ = p₀, p₀ − R p₀ = 0 and M = R. Turning about the origin needs no translation.',
  'transforms.pivotFixed_identity': 'R = I: there is no turn, so R p₀ = p₀, p₀ − R p₀ = 0 and M = R = I.',
  'transforms.pivotFixed_axis':
    'p₀ lies on the axis of R, n = {axis}: R alone leaves it where it is, R p₀ = p₀, so p₀ − R p₀ = 0 and M = R. The axis through p₀ is R’s own axis, through the origin.',
  'transforms.pivotFixed_digits':
    'R p₀ = p₀ to {digits} decimals: R alone moves p₀ by only {moved}, so M = R at every digit printed.',
  'transforms.pivotSteps':
    'Play the steps: T(−p₀) brings p₀ (the small dot the teapot carries along) to the origin, R turns there, T(p₀) brings it back. M keeps R as its linear part; its translation p₀ − R p₀ is just what keeps p₀ in place.',

  'transforms.baryHeading': 'Rotation about the barycenter of a mesh',
  'transforms.baryIntro':
    'The teapot’s N = {n} vertices pᵢ (each once: the very vertices the view draws), placed at t = {t}. Its barycenter is their mean; beside it, the centre of its bounding box:',
  'transforms.baryDistance':
    'p̄ and the box centre are {distance} apart (in the teapot’s own coordinates, p̄ = {mesh} and the box centre is {box}): the spout and the handle are not alike. M = T(p̄) R T(−p̄) is the rotation about p₀ with p₀ = p̄.',
  'transforms.baryKind':
    'A word on p̄: the mean of the vertices depends on how the surface was cut into triangles. Where the mesh is denser, its vertices pull p̄ towards them; p̄ is neither the centre of mass of the solid teapot nor that of its surface. To turn a shape in place, any point inside it does the job: p̄ is the one the exercise asks for, and it costs one sum.',

  'transforms.inverseHeading': 'The inverse of M = [sR t; 0 1]',
  'transforms.inverseIntro':
    'M = T(t) R S(s) = [sR t; 0 1] scales by s, turns by R, then moves by t. To undo it, undo each step in the reverse order, with R⁻¹ = Rᵀ:',
  'transforms.inverseCheck':
    'The lecture’s answer compared with mat4.invert, computed numerically: largest difference {error}.',
  'transforms.detNote': 'det M = s³ = {det} (s = {s}): M has an inverse for every s ≠ 0.',
  'transforms.productCheck': 'M M⁻¹ = I: largest difference {error}.',
  'transforms.reflection':
    's = {s} < 0, so det M = {det} < 0: sR = |s| (−I) R is the turn R, a point reflection −I through the origin and a scale. The teapot comes out mirrored, inside out. M still has an inverse, and M⁻¹ = [(1/s) Rᵀ, −(1/s) Rᵀ t; 0 1] holds as it is, with s negative.',
  'transforms.inverseSteps':
    'Play: up to animation t = ½ the steps of M (S, then R, then T: right to left); after, those of M⁻¹ (T(−t), then Rᵀ, then S(1/s)), and the teapot comes back to where it started: M⁻¹ M = I. The faint teapot stays at M.',

  'transforms.storageHeading': 'One matrix, handed to three.js, gl-matrix and GLSL',
  'transforms.storageIntro': 'This mode’s M, as the lecture writes it (row by row), and as each library stores it:',
  'transforms.storageIntroOrder':
    'M₁ = TR, as the lecture writes it (row by row), and as each library stores it (M₂ is built in the code below):',
  'transforms.productsHeading': 'Products: multiply and premultiply',
  'transforms.productsCode': 'three.js: multiply and premultiply',
  'transforms.productsIntro':
    'In three.js, a.multiply(b) sets a to a·b, and a.premultiply(b) sets a to b·a: the lecture’s product of matrices, with b on the right or on the left.',
  'transforms.object3dHeading': 'Object3D: position, rotation, scale → T·R·S',
  'transforms.object3dCode': 'three.js: Object3D',
  'transforms.object3dOrder':
    'An Object3D builds its matrix from its position, rotation (or quaternion) and scale, always as T·R·S: the scale first, then the turn, then the move. M₁ = TR is an Object3D at position t:',
  'transforms.object3dPivot':
    'An Object3D builds its matrix from its position, rotation and scale, always as T·R·S. A rotation about a point p has that form, M = T(p − R p)·R: the Object3D is turned by R and placed at p − R p (not at p):',
  'transforms.object3dInverse':
    'An Object3D builds its matrix from its position, rotation and scale, always as T·R·S: M = [sR t; 0 1] is exactly that, with position t, rotation R and scale s:',
  'transforms.chainHeading': 'A chain of local calls',
  'transforms.chainCode': 'three.js: local calls',
  'transforms.chainIntro':
    'obj.translateX(…), obj.rotateZ(…) and the like move obj in its own frame: each one multiplies obj.matrix on the right. So the code reads left to right in the order of the product it builds, and the last call is the first to act on the points. (A scale is not such a call: whichever line sets obj.scale, it acts first.)',
  'transforms.slideHeading': '“Left to right”, made precise',
  'transforms.slideRemark':
    'The slide warns that some libraries (old OpenGL, three.js) apply transforms “left to right”, with a transposed matrix multiplication.',
  'transforms.slidePrecise':
    'Said precisely: the maths is the lecture’s, column vectors and p′ = M p, and in T·R the rotation acts first. What is transposed is the storage: .elements, gl-matrix and GLSL keep the 16 numbers column by column, so read row by row they look like Mᵀ (compare the layouts above). And “left to right” is the order of the code: chained local calls (as glTranslate and glRotate did in old OpenGL) each multiply on the right, so they are written in the order of the product, T then R, while on the points R acts first.',

  'transforms.exercisesHeading': 'The lecture’s exercises',
  'transforms.exercisesNote':
    'The slide “Exercices sur les Transformations Affines” asks for three matrices: a rotation R about any point p₀, the rotation of a mesh about its barycenter, and the inverse of M = [sR t; 0 1]. This page shows them worked out, in its last three modes.',
  'transforms.exercisesGo':
    'To try them yourself first, in numbers and then as formulas, with hints and checked answers:',
  'transforms.exercisesLink': 'the sheet of these three exercises',
};

const fr: Record<keyof typeof en, string> = {
  'transforms.controls': 'La transformation',
  'transforms.mode': 'Ce qui est montré',
  'transforms.modeOrder': 'TR ou RT',
  'transforms.modePivot': 'Autour de p₀',
  'transforms.modeBary': 'Autour du barycentre',
  'transforms.modeInverse': 'Inverse de sR + t',
  'transforms.rotationHint': 'R par ses angles d’Euler : la même R dans tous les modes.',
  'transforms.conventionHint':
    'XYZ (en majuscules) : angles intrinsèques, chaque rotation se fait autour des axes propres de l’objet, tels que les rotations précédentes les ont laissés, et R = Rx Ry Rz. xyz (en minuscules) : angles extrinsèques, chaque rotation se fait autour des axes fixes du monde, x d’abord, et R = Rz Ry Rx. Ainsi, XYZ avec (α, β, γ) est zyx avec (γ, β, α).',
  'transforms.trans': 'Translation t',
  'transforms.p0': 'Pivot p₀',
  'transforms.s': 'Échelle s',
  'transforms.sHint': 's < 0 est permis : cela ajoute une symétrie centrale (det M = s³ < 0). s = 0 n’a pas d’inverse.',
  'transforms.scaleZero':
    's = 0 écrase tout sur le point t : M n’a pas d’inverse (det M = s³ = 0). La dernière valeur de s est conservée.',
  'transforms.scaleRange': '|s| doit être compris entre {min} et {max}. La dernière valeur de s est conservée.',
  'transforms.reasonScaleZero': 's = 0 n’a pas d’inverse (det M = s³ = 0)',
  'transforms.reasonScaleRange': 'il faut |s| entre {min} et {max}',
  'transforms.play': 'Lancer les étapes',
  'transforms.reasonOtherMode': 'inutilisé dans ce mode (seulement mode={modes})',
  'transforms.codeAsWritten': 'écrit comme se lit la formule',
  'transforms.codeAsActing': 'la même M, construite dans l’ordre où ses étapes agissent sur un point',
  'transforms.codeNoEulerOrder': '{convention} : pas d’ordre d’Euler dans three.js',

  'transforms.stageHeading': 'Les étapes et M',
  'transforms.stepOf': 'Étape {k} sur {n} :',
  'transforms.stepDone': 'Terminé.',
  'transforms.stepR': 'R la fait tourner de {angle} autour de l’origine',
  'transforms.stepRt': 'Rᵀ la fait tourner en sens inverse de {angle} autour de l’origine',
  'transforms.stepT': 'T la déplace de t = {t}',
  'transforms.stepTminus': 'M⁻¹ commence : T(−t) annule le déplacement',
  'transforms.stepTp0': 'T(p₀) ramène p₀ à sa place',
  'transforms.stepTminusp0': 'T(−p₀) amène p₀ à l’origine',
  'transforms.stepTbar': 'T(p̄) ramène p̄ à sa place',
  'transforms.stepTminusbar': 'T(−p̄) amène p̄ à l’origine',
  'transforms.stepS': 'S lui applique l’homothétie de centre l’origine et de rapport s = {s}',
  'transforms.stepSinv': 'S(1/s) lui applique le rapport 1/s = {sInv} : retour au départ',
  'transforms.orderRight': 'les facteurs de droite agissent d’abord. Dans M₁ = TR, {m1} ; dans M₂ = RT, {m2}.',
  'transforms.orderLeft':
    'puis les facteurs de gauche. Dans M₁ = TR, {m1} ; dans M₂ = RT, {m2} : déjà déplacée, la théière décrit un arc autour de l’axe de R, qui passe par l’origine.',
  'transforms.orderLeftSame': 'puis les facteurs de gauche. Dans M₁ = TR, {m1} ; dans M₂ = RT, {m2}. {why}',
  'transforms.done_order':
    'M₁ = TR a fait tourner la théière sur place, puis l’a déplacée de t ; M₂ = RT l’a d’abord déplacée, puis l’a fait tourner autour de l’origine : elle arrive en Rt, et non en t.',
  'transforms.done_orderSame': 'M₁ = TR et M₂ = RT arrivent au même endroit. {why}',
  'transforms.done_pivot': 'La théière a tourné autour de p₀ : p₀ est revenu à sa place, M p₀ = p₀.',
  'transforms.done_barycenter': 'La théière a tourné autour de son barycentre p̄, qui n’a pas bougé.',
  'transforms.done_inverse': 'M⁻¹ M = I : la théière est revenue à son point de départ.',
  'transforms.describe': 'La théière déplacée étape par étape ({mode}). {step}',
  'transforms.start': 'départ',
  'transforms.startInverse': 'départ, et M⁻¹M',
  'transforms.boxCentreShort': 'centre de la boîte',

  'transforms.orderHeading': 'TR n’est pas RT',
  'transforms.orderHeadingSame': 'Ici, TR = RT',
  'transforms.orderIntro':
    'La diapositive : en général, une rotation r et une translation t ne commutent pas, r ∘ t ≠ t ∘ r, donc M₁ = TR ≠ RT = M₂. Les matrices s’appliquent aux coordonnées de droite à gauche : dans M₁ p = T(R p), c’est R qui agit en premier.',
  'transforms.orderCheck':
    'Les produits T(t)·R et R·T(t), calculés numériquement, donnent bien ces blocs : plus grand écart {error}.',
  'transforms.orderArc':
    'RT envoie l’origine de la théière en Rt = {Rt}, et non en t : R fait tourner t de {angle} autour de son axe n = {axis} (qui passe par l’origine) ; t parcourt donc un cercle autour de cet axe, de rayon ‖t − (t·n) n‖ = {radius} : c’est l’arc que dessine la vue. La corde de t à Rt mesure ‖Rt − t‖ = {chord} : t − Rt = {diff}.',
  'transforms.orderSame': 'Ici, TR = RT : {why} Modifiez t ou R pour les voir différer.',
  'transforms.orderWhy_zero':
    't = 0 : il n’y a aucun déplacement à placer avant ou après la rotation, donc TR = RT = R.',
  'transforms.orderWhy_identity': 'R = I : il n’y a pas de rotation, donc TR = RT = T(t).',
  'transforms.orderWhy_axis':
    't est sur l’axe de R, n = {axis} : la rotation laisse t en place, Rt = t ; la théière, amenée d’abord en t, y tourne donc sur elle-même.',
  'transforms.orderWhy_digits':
    'Rt = t à {digits} décimales : R ne déplace t que de {chord}, donc TR = RT à tous les chiffres affichés.',
  'transforms.orderRightToLeft':
    'La rotation se fait toujours autour d’un axe qui passe par l’origine : dans TR, la théière est encore à l’origine quand R agit, elle tourne donc sur place ; dans RT, elle a déjà été amenée en t, elle tourne donc autour de cet axe, sauf si t est dessus. Les pointillés relient l’origine au début et à la fin de chaque rotation.',

  'transforms.pivotHeading': 'Rotation autour d’un point p₀',
  'transforms.pivotIntro':
    'La rotation se fait toujours autour de l’origine. Pour tourner autour d’un point p₀ : on amène p₀ à l’origine, on tourne, puis on le ramène. Trois étapes, à lire de droite à gauche.',
  'transforms.fixedCheck':
    'Vérification : M {p} = {Mp} = {p} (plus grand écart {error}) ; le produit des trois facteurs, calculé numériquement, comparé à la forme par blocs : {product}.',
  'transforms.pivotAlone':
    'R seule tourne autour de l’origine : elle emmènerait p₀ le long de l’arc en pointillés jusqu’en R p₀ = {Rp}, à {moved} de là.',
  'transforms.pivotFixed_zero':
    'p₀ = 0 : le pivot est l’origine, donc R p₀ = p₀, p₀ − R p₀ = 0 et M = R. Tourner autour de l’origine ne demande aucune translation.',
  'transforms.pivotFixed_identity': 'R = I : il n’y a pas de rotation, donc R p₀ = p₀, p₀ − R p₀ = 0 et M = R = I.',
  'transforms.pivotFixed_axis':
    'p₀ est sur l’axe de R, n = {axis} : R seule le laisse en place, R p₀ = p₀, donc p₀ − R p₀ = 0 et M = R. L’axe qui passe par p₀ est l’axe même de R, qui passe par l’origine.',
  'transforms.pivotFixed_digits':
    'R p₀ = p₀ à {digits} décimales : R seule ne déplace p₀ que de {moved}, donc M = R à tous les chiffres affichés.',
  'transforms.pivotSteps':
    'Pendant l’animation, T(−p₀) amène p₀ (le petit point que la théière emporte) à l’origine, R y fait tourner la théière, T(p₀) ramène p₀ à sa place. M garde R comme partie linéaire ; sa translation p₀ − R p₀ est exactement ce qui laisse p₀ en place.',

  'transforms.baryHeading': 'Rotation autour du barycentre d’un maillage',
  'transforms.baryIntro':
    'Les N = {n} sommets pᵢ de la théière (chacun une fois : ceux-là mêmes que dessine la vue), placés en t = {t}. Son barycentre est leur moyenne ; à côté, le centre de sa boîte englobante :',
  'transforms.baryDistance':
    'p̄ et le centre de la boîte sont à {distance} l’un de l’autre (dans les coordonnées propres de la théière, p̄ = {mesh} et le centre de la boîte vaut {box}) : le bec et l’anse ne se ressemblent pas. M = T(p̄) R T(−p̄) est la rotation autour de p₀, avec p₀ = p̄.',
  'transforms.baryKind':
    'Un mot sur p̄ : la moyenne des sommets dépend de la façon dont la surface a été découpée en triangles. Là où le maillage est plus serré, ses sommets attirent p̄ ; p̄ n’est ni le centre de masse de la théière pleine, ni celui de sa surface. Pour faire tourner une forme sur elle-même, n’importe quel point intérieur convient : p̄ est celui que demande l’exercice, et il ne coûte qu’une somme.',

  'transforms.inverseHeading': 'L’inverse de M = [sR t ; 0 1]',
  'transforms.inverseIntro':
    'M = T(t) R S(s) = [sR t ; 0 1] met la théière à l’échelle s, puis R la fait tourner, puis T la déplace de t. Pour l’inverser, on défait chaque étape dans l’ordre inverse, avec R⁻¹ = Rᵀ :',
  'transforms.inverseCheck':
    'La réponse du cours comparée à mat4.invert, calculé numériquement : plus grand écart {error}.',
  'transforms.detNote': 'det M = s³ = {det} (s = {s}) : M est inversible pour tout s ≠ 0.',
  'transforms.productCheck': 'M M⁻¹ = I : plus grand écart {error}.',
  'transforms.reflection':
    's = {s} < 0, donc det M = {det} < 0 : sR = |s| (−I) R enchaîne la rotation R, la symétrie centrale −I par rapport à l’origine et une mise à l’échelle. La théière ressort en miroir, retournée. M reste inversible, et M⁻¹ = [(1/s) Rᵀ, −(1/s) Rᵀ t ; 0 1] vaut telle quelle, avec s négatif.',
  'transforms.inverseSteps':
    'Pendant la première moitié de l’animation (jusqu’à t = ½), les étapes de M (S, puis R, puis T : de droite à gauche) ; ensuite celles de M⁻¹ (T(−t), puis Rᵀ, puis S(1/s)), et la théière revient à son point de départ : M⁻¹ M = I. La théière pâle reste en M.',

  'transforms.storageHeading': 'Une matrice, passée à three.js, gl-matrix et GLSL',
  'transforms.storageIntro':
    'La matrice M de ce mode, telle que le cours l’écrit (ligne par ligne), et telle que chaque bibliothèque la range :',
  'transforms.storageIntroOrder':
    'M₁ = TR, telle que le cours l’écrit (ligne par ligne), et telle que chaque bibliothèque la range (M₂ est construite dans le code plus bas) :',
  'transforms.productsHeading': 'Produits : multiply et premultiply',
  'transforms.productsCode': 'three.js : multiply et premultiply',
  'transforms.productsIntro':
    'Dans three.js, a.multiply(b) remplace a par a·b, et a.premultiply(b) par b·a : le produit de matrices du cours, avec b à droite ou à gauche.',
  'transforms.object3dHeading': 'Object3D : position, rotation, échelle → T·R·S',
  'transforms.object3dCode': 'three.js : Object3D',
  'transforms.object3dOrder':
    'Un Object3D construit sa matrice à partir de sa position, de sa rotation (ou de son quaternion) et de son échelle, toujours sous la forme T·R·S : d’abord l’échelle, puis la rotation, puis le déplacement. M₁ = TR est un Object3D placé en t :',
  'transforms.object3dPivot':
    'Un Object3D construit sa matrice à partir de sa position, de sa rotation et de son échelle, toujours sous la forme T·R·S. Une rotation autour d’un point p a cette forme, M = T(p − R p)·R : R fait tourner l’Object3D, placé en p − R p (et non en p) :',
  'transforms.object3dInverse':
    'Un Object3D construit sa matrice à partir de sa position, de sa rotation et de son échelle, toujours sous la forme T·R·S : M = [sR t ; 0 1] est exactement cela, avec la position t, la rotation R et l’échelle s :',
  'transforms.chainHeading': 'Une suite d’appels locaux',
  'transforms.chainCode': 'three.js : appels locaux',
  'transforms.chainIntro':
    'obj.translateX(…), obj.rotateZ(…) et les appels du même genre déplacent obj dans son propre repère : chacun multiplie obj.matrix à droite. Le code se lit donc de gauche à droite dans l’ordre du produit qu’il construit, et le dernier appel est le premier à agir sur les points. (L’échelle n’est pas un tel appel : quelle que soit la ligne qui fixe obj.scale, elle agit en premier.)',
  'transforms.slideHeading': '« De gauche à droite », précisément',
  'transforms.slideRemark':
    'La diapositive prévient que certaines bibliothèques (ancien OpenGL, Three.js) appliquent les transformations « de gauche à droite », en utilisant une multiplication matricielle transposée.',
  'transforms.slidePrecise':
    'Plus précisément : les mathématiques sont celles du cours, vecteurs colonnes et p′ = M p, et dans T·R c’est la rotation qui agit en premier. Ce qui est transposé, c’est le rangement : .elements, gl-matrix et GLSL gardent les 16 nombres colonne par colonne, si bien que, lus ligne par ligne, ils ressemblent à Mᵀ (comparez les dispositions ci-dessus). Et « de gauche à droite », c’est l’ordre du code : les appels locaux enchaînés (comme glTranslate et glRotate dans l’ancien OpenGL) multiplient chacun à droite ; on les écrit donc dans l’ordre du produit, T puis R, alors que sur les points c’est R qui agit d’abord.',

  'transforms.exercisesHeading': 'Les exercices du cours',
  'transforms.exercisesNote':
    'La diapositive « Exercices sur les Transformations Affines » demande trois matrices : une rotation R autour d’un point p₀ quelconque, la rotation d’un maillage autour de son barycentre, et l’inverse de M = [sR t ; 0 1]. Cette page les montre résolues, dans ses trois derniers modes.',
  'transforms.exercisesGo':
    'Pour les chercher d’abord vous-même, en nombres puis en formules, avec indices et correction :',
  'transforms.exercisesLink': 'la feuille de ces trois exercices',
};

export const messages: PageCatalog = { en, fr };

// its keys join the site's MessageKey (src/i18n): every t(key) is type-checked
declare module '../../i18n' {
  interface PageMessages extends Record<keyof typeof en, string> {}
}
