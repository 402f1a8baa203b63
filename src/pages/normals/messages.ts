/** The normals page's own strings, bundled with this page only (the site's shared ones are in src/i18n). */
import type { PageCatalog } from '../../i18n';

const en = {
  'normals.byM': 'normals by M (wrong)',
  'normals.byN': 'normals by N = (M⁻¹)ᵀ (right)',
  'normals.byC': 'normals by the cofactor C = det(M)(M⁻¹)ᵀ (right)',
  'normals.viewByM': 'by M (wrong)',
  'normals.viewByN': 'by (M⁻¹)ᵀ (right)',
  'normals.viewByC': 'by cofactor C = det(M)(M⁻¹)ᵀ',
  'normals.lanesHeading': 'The two renders',
  'normals.legend':
    'The same mesh under the same M, the same camera and the same light: only the normal matrix differs. At a few vertices, n′ in the render’s colour, the tangent t′ = M t in green, and the arrow’s number: the table below gives the angle between them (always 90° on the right).',
  'normals.maxError':
    'Largest angle between M n and N n over the {count} vertices: {angle}, at vertex {vertex} (the purple dot).',
  'normals.maxErrorNone': 'No vertex keeps both M n and N n: M flattens the mesh to a line or a point.',
  'normals.drawnAt': 'drawn at ×{k} to fit the view (a uniform scale: the normals do not change)',
  'normals.stageSingular':
    'M is singular: (M⁻¹)ᵀ does not exist; the right render uses the cofactor matrix det(M)·(M⁻¹)ᵀ.',
  'normals.stageMirror':
    'det M < 0, a mirror: the triangles’ winding is reversed, so the front face is flipped too (as three.js does).',
  'normals.stageMirrorUnfixed':
    'det M < 0, a mirror, and the front face is not flipped: the renderer culls the outside and shows the inside of the mesh.',
  'normals.describe':
    'the {mesh} twice under M: on the left its normals transformed by M, on the right by (M⁻¹)ᵀ; the largest angle between them is {error}',
  'normals.tableHeading': 'The arrows: is n′ still perpendicular to t′?',
  'normals.tableIntro':
    'At each arrow’s vertex the tangent t is the one for which M n is furthest from perpendicular to M t. n′ · t′ is the dot product of the unit vectors: the cosine of their angle.',
  'normals.tableCaption': 'The angle between n′ and t′ = M t, and n′ · t′, in each render',
  'normals.vertex': 'Arrow (vertex)',
  'normals.angleByM': '∠ by M',
  'normals.angleByN': '∠ by N',
  'normals.dotByM': 'n′ · t′ by M',
  'normals.dotByN': 'n′ · t′ by N',
  'normals.neverPast90':
    'M is invertible: (M n) · (N n) = nᵀ Mᵀ (M⁻¹)ᵀ n = nᵀ (M⁻¹ M)ᵀ n = n · n > 0, for det M < 0 too: the wrong normal is always less than 90° off the right one, and the more unevenly M stretches, the closer it comes to 90°.',
  'normals.exactly90':
    'M is singular: with the cofactor matrix, (M n) · (C n) = nᵀ Mᵀ C n = det(M) n · n = 0: wherever both are non-zero, the wrong normal is exactly 90° off the right one.',
  'normals.derivationHeading': 'Why N = (M⁻¹)ᵀ, with your M',
  'normals.derivationIntro': 'The lecture’s derivation, at the vertex of arrow 1.',
  'normals.step1': '1. t is tangent to the surface at p: n · t = 0.',
  'normals.step2':
    '2. After the transform, t′ = M t is tangent to the new surface (the green arrow shows its direction only, at a fixed length), and the new normal n′ = N n must stay perpendicular to it.',
  'normals.step3': '3. As a product of matrices:',
  'normals.step4':
    '4. Since nᵀ t = 0 for every tangent, this is 0 as soon as Nᵀ M = Id, hence N = (M⁻¹)ᵀ. With your M:',
  'normals.step4Singular':
    '4. Here M is singular: (M⁻¹)ᵀ does not exist. The cofactor matrix C = det(M)·(M⁻¹)ᵀ is defined for every M, with Cᵀ M = det(M) I: it still keeps (C n) · (M t) = det(M) n · t = 0.',
  'normals.wrongHeading': 'And with N = M (the left render)',
  'normals.wrongNote':
    'Mᵀ M is not a multiple of I: here the cosine of (M n, M t) is not 0 (it is 5 × 10⁻⁵ or more), so M n is not normal to the transformed surface.',
  'normals.wrongNoteHere':
    'Mᵀ M is not a multiple of I, yet at this vertex the cosine of (M n, M t) is 0 to 4 decimals (below 5 × 10⁻⁵): n is an eigenvector of Mᵀ M (Mᵀ M n ∥ n), so M n is normal here all the same. Not at every vertex of every mesh.',
  'normals.wrongNoteSimilar':
    'Mᵀ M = s² I with s = {s}: (M n) · (M t) = s² n · t = 0, so here M n is a normal too (only its length is off).',
  'normals.casesHeading': 'When N = M, when N ∝ M, and why translations do not matter',
  'normals.hereRotation':
    'Your M is a rotation: Mᵀ M = I, so (M⁻¹)ᵀ = M. The two renders are the same (largest entry of |N − M|: {diff}).',
  'normals.hereOrthogonalMirror':
    'Your M is orthogonal with det −1 (a rotation and a mirror): (M⁻¹)ᵀ = M again (largest entry of |N − M|: {diff}); only the winding changes.',
  'normals.hereUniform':
    'Your M is a uniform scale s = {s} times a rotation (or a mirror): Mᵀ M = s² I, so N = M / s²: M n has the right direction, renormalizing is enough.',
  'normals.hereGeneral':
    'Your M stretches unevenly (Mᵀ M is not a multiple of I): N is not proportional to M, and M n is off by up to {angle}.',
  'normals.hereGeneralNoError':
    'Your M stretches unevenly (Mᵀ M is not a multiple of I), yet on this mesh M n has the right direction at every vertex: the cube’s normals are eigenvectors of Mᵀ M, so M scales the cube along its own axes (then perhaps turns it). Try the sphere.',
  'normals.hereEigen':
    'Your M stretches unevenly (Mᵀ M is not a multiple of I), yet on this mesh M n has the right direction at every vertex: all its normals are eigenvectors of Mᵀ M. Try the sphere.',
  'normals.hereNearlyEigen':
    'Your M stretches unevenly (Mᵀ M is not a multiple of I), yet on this mesh M n stays within 0.005° of the right normal at every vertex: its normals are close to eigenvectors of Mᵀ M, though not on them.',
  'normals.hereSingular': 'Your M is singular: see the cofactor matrix below.',
  'normals.caseRotation': 'A rotation R: R⁻¹ = Rᵀ, so (R⁻¹)ᵀ = R and N = M.',
  'normals.caseUniform':
    'A uniform scale s R: ((s R)⁻¹)ᵀ = R / s = M / s², N ∝ M: M n has the right direction and the wrong length, and normalizing it (the fragment shader does) is enough.',
  'normals.caseTranslation':
    'A translation moves points, not directions: a normal is (n, 0), with w = 0, so the last column of the 4×4 never reaches it. The two renders here are moved by ∓{offset}: neither normal matrix depends on it.',
  'normals.slideRemark':
    'The slide calls the normal transform “trivial on translation, rotation, and scaling”: quite right for a uniform scaling. A non-uniform scale such as (2, 0.5, 1) is already the general case: it is what the left render gets wrong.',
  'normals.codeHeading': 'In a shader, and in three.js',
  'normals.glslLecture': 'GLSL, as on the slide',
  'normals.wNote':
    'Careful with the 4×4: for M = [A t; 0 1], (M⁻¹)ᵀ = [A⁻ᵀ 0; −(A⁻¹t)ᵀ 1], whose last row is not (0, 0, 0, 1). The right render’s uModel (your M moved by {offset}) has the last row {row}, so at arrow 1 normal.w = {w}, not 0: keep normal.xyz and normalize it (normalize(normal) would count w).',
  'normals.wNoteSingular':
    'With a singular Model, inverse() has no answer: GLSL gives undefined values (often infinities or NaN).',
  'normals.glslFixed': 'GLSL, what to write',
  'normals.fixedWhy':
    'A normal needs the 3×3 part only, and inverse() at every vertex is costly: compute the normal matrix once on the CPU and pass it as a uniform, as this page does.',
  'normals.glslUniform': 'The uniform the right render gets',
  'normals.threeCode': 'three.js',
  'normals.threeOwn':
    'three.js’s own materials do not use it: every frame they set object.normalMatrix from modelViewMatrix (the camera’s View times matrixWorld), so their normals and lights are in view space. And for an object whose matrixWorld has det < 0, three.js flips the front face itself.',
  'normals.mirrorHeading': 'det M < 0 (a mirror), singular M',
  'normals.mirrorNow': 'det M = {det} < 0: M is a mirror.',
  'normals.mirrorNot': 'det M = {det} > 0: no mirror. Try the “Mirror” preset.',
  'normals.mirrorSingular': 'det M = 0: M is singular (below).',
  'normals.mirrorText':
    'N = (M⁻¹)ᵀ still turns the normals outwards: the lighting stays right. But a mirror reverses every triangle: counter-clockwise seen from outside becomes clockwise. A renderer that culls back faces then culls the outside and shows the inside of the far half, lit from behind. The fix: flip the front face when det M < 0 (gl.frontFace(gl.CW)). three.js does it itself when matrixWorld has det < 0; this page’s shader takes M as a uniform, so three.js cannot know:',
  'normals.flip': 'Flip the front face when det M < 0',
  'normals.mirrorFixed': 'Flipped: both renders show the outside.',
  'normals.mirrorUnfixed':
    'Not flipped: both renders show the inside of the mesh, its normals pointing away from you, in the dark.',
  'normals.singularHeading': 'Singular M: the cofactor matrix',
  'normals.singularNow':
    'M flattens the mesh onto a plane: M⁻¹ does not exist, nor does (M⁻¹)ᵀ. The cofactor matrix C = det(M)·(M⁻¹)ᵀ, defined for every M (Mᵀ C = det(M) I), still gives the right directions: every normal goes to ± the plane’s normal {plane} (or to 0), and the right render is lit as a flat shape should be. By M, every normal lies in the plane: 90° off.',
  'normals.singularRank1':
    'M flattens the mesh to a line or a point: even the cofactor matrix is 0, no normal is left.',
  'normals.singularNot':
    'When M flattens space (det M = 0), (M⁻¹)ᵀ does not exist. The cofactor matrix C = det(M)·(M⁻¹)ᵀ is defined for every M and gives the same directions up to the factor det M (reversed when det M < 0). Try the “Flattened” preset.',
  'normals.meshSphere': 'sphere',
  'normals.meshTorus': 'torus',
  'normals.meshCube': 'cube',
  'normals.meshTeapot': 'Utah teapot',
  'normals.controlsHeading': 'The model matrix M',
  'normals.presets': 'Presets',
  'normals.presetStretch': 'Stretch (2, 0.5, 1)',
  'normals.presetShear': 'Shear',
  'normals.presetRotation': 'Rotation (N = M)',
  'normals.presetUniform': 'Uniform scale (N ∝ M)',
  'normals.presetMirror': 'Mirror (det < 0)',
  'normals.presetFlat': 'Flattened (det = 0)',
  'normals.modelIs':
    'M = K · Ry(θ): the mesh is first turned by θ about y, then K scales it (its diagonal sx, sy, sz) and shears it (above the diagonal: x′ = sx·x + xy·y + xz·z, y′ = sy·y + yz·z, z′ = sz·z).',
  'normals.scale': 'Scales sx, sy, sz (K’s diagonal)',
  'normals.shear': 'Shears xy, xz, yz (above K’s diagonal)',
  'normals.typeM': 'Type or paste K as a 3×3 matrix (m)',
  'normals.mHint': 'A matrix typed here (the URL’s m) wins over the scales and shears: M = m · Ry(θ).',
  'normals.mWins':
    'K is the matrix typed below (m), which wins: the scales and shears above are not used until you change one.',
  'normals.mesh': 'Mesh',
  'normals.arrows': 'Arrows n′ and t′',
} as const;

const fr: Record<keyof typeof en, string> = {
  'normals.byM': 'normales par M (fausses)',
  'normals.byN': 'normales par N = (M⁻¹)ᵀ (justes)',
  'normals.byC': 'normales par la comatrice C = det(M)(M⁻¹)ᵀ (justes)',
  'normals.viewByM': 'par M (faux)',
  'normals.viewByN': 'par (M⁻¹)ᵀ (juste)',
  'normals.viewByC': 'par la comatrice C (juste)',
  'normals.lanesHeading': 'Les deux rendus',
  'normals.legend':
    'Le même maillage transformé par la même M, avec la même caméra et la même lumière : seule la matrice des normales change. En quelques sommets, n′ dans la couleur du rendu, la tangente t′ = M t en vert, et le numéro de la flèche : le tableau ci-dessous donne l’angle entre les deux (toujours 90° dans le rendu de droite).',
  'normals.maxError':
    'Plus grand angle entre M n et N n sur les {count} sommets : {angle}, au sommet {vertex} (le point violet).',
  'normals.maxErrorNone':
    'En aucun sommet M n et N n ne sont tous deux non nuls : M écrase le maillage sur une droite ou un point.',
  'normals.drawnAt': 'dessiné à l’échelle ×{k} pour tenir dans la vue (une homothétie : les normales ne changent pas)',
  'normals.stageSingular':
    'M est singulière : (M⁻¹)ᵀ n’existe pas ; le rendu de droite utilise la comatrice det(M)·(M⁻¹)ᵀ.',
  'normals.stageMirror':
    'det M < 0, un miroir : l’orientation des triangles est inversée, la face avant l’est donc aussi (comme le fait three.js).',
  'normals.stageMirrorUnfixed':
    'det M < 0, un miroir, et la face avant n’est pas inversée : le moteur de rendu élimine l’extérieur et montre l’intérieur du maillage.',
  'normals.describe':
    'le maillage ({mesh}), deux fois transformé par M : à gauche, ses normales transformées par M, à droite par (M⁻¹)ᵀ ; le plus grand angle entre elles vaut {error}',
  'normals.tableHeading': 'Les flèches : n′ reste-t-elle perpendiculaire à t′ ?',
  'normals.tableIntro':
    'Au sommet de chaque flèche, la tangente t retenue est celle pour laquelle M n s’éloigne le plus de la perpendiculaire à M t. n′ · t′ est le produit scalaire des vecteurs unitaires : le cosinus de leur angle.',
  'normals.tableCaption': 'L’angle entre n′ et t′ = M t, et n′ · t′, dans chaque rendu',
  'normals.vertex': 'Flèche (sommet)',
  'normals.angleByM': '∠ par M',
  'normals.angleByN': '∠ par N',
  'normals.dotByM': 'n′ · t′ par M',
  'normals.dotByN': 'n′ · t′ par N',
  'normals.neverPast90':
    'M est inversible : (M n) · (N n) = nᵀ Mᵀ (M⁻¹)ᵀ n = nᵀ (M⁻¹ M)ᵀ n = n · n > 0, y compris quand det M < 0 : la normale fausse s’écarte toujours de moins de 90° de la bonne, et s’approche d’autant plus de 90° que M étire inégalement.',
  'normals.exactly90':
    'M est singulière : avec la comatrice, (M n) · (C n) = nᵀ Mᵀ C n = det(M) n · n = 0 : partout où aucune des deux n’est nulle, la normale fausse est à exactement 90° de la bonne.',
  'normals.derivationHeading': 'Pourquoi N = (M⁻¹)ᵀ, avec votre M',
  'normals.derivationIntro': 'La démonstration du cours, au sommet de la flèche 1.',
  'normals.step1': '1. t est tangent à la surface en p : n · t = 0.',
  'normals.step2':
    '2. Après transformation, t′ = M t est tangent à la nouvelle surface (la flèche verte n’en montre que la direction, à longueur fixe), et la nouvelle normale n′ = N n doit lui rester perpendiculaire.',
  'normals.step3': '3. Sous forme de produit matriciel :',
  'normals.step4':
    '4. Comme nᵀ t = 0 pour toute tangente, c’est nul dès que Nᵀ M = Id, d’où N = (M⁻¹)ᵀ. Avec votre M :',
  'normals.step4Singular':
    '4. Ici M est singulière : (M⁻¹)ᵀ n’existe pas. La comatrice C = det(M)·(M⁻¹)ᵀ est définie pour toute M, avec Cᵀ M = det(M) I : elle garde (C n) · (M t) = det(M) n · t = 0.',
  'normals.wrongHeading': 'Et avec N = M (le rendu de gauche)',
  'normals.wrongNote':
    'Mᵀ M n’est pas un multiple de I : ici le cosinus de (M n, M t) n’est pas nul (il vaut au moins 5 × 10⁻⁵), M n n’est donc pas normale à la surface transformée.',
  'normals.wrongNoteHere':
    'Mᵀ M n’est pas un multiple de I, et pourtant en ce sommet le cosinus de (M n, M t) est nul à 4 décimales (moins de 5 × 10⁻⁵) : n est un vecteur propre de Mᵀ M (Mᵀ M n ∥ n), M n y est donc normale quand même. Ce n’est pas vrai en tout sommet de tout maillage.',
  'normals.wrongNoteSimilar':
    'Mᵀ M = s² I avec s = {s} : (M n) · (M t) = s² n · t = 0, ici M n est donc normale elle aussi (seule sa longueur est fausse).',
  'normals.casesHeading': 'Quand N = M, quand N ∝ M, et pourquoi les translations ne comptent pas',
  'normals.hereRotation':
    'Votre M est une rotation : Mᵀ M = I, donc (M⁻¹)ᵀ = M. Les deux rendus sont identiques (plus grand coefficient de |N − M| : {diff}).',
  'normals.hereOrthogonalMirror':
    'Votre M est orthogonale de déterminant −1 (une rotation et un miroir) : là encore (M⁻¹)ᵀ = M (plus grand coefficient de |N − M| : {diff}) ; seule l’orientation des triangles change.',
  'normals.hereUniform':
    'Votre M est une similitude : une homothétie de rapport s = {s} composée avec une rotation (ou un miroir). Mᵀ M = s² I, donc N = M / s² : M n a la bonne direction, il suffit de la renormaliser.',
  'normals.hereGeneral':
    'Votre M étire inégalement (Mᵀ M n’est pas un multiple de I) : N n’est pas proportionnelle à M, et M n s’écarte de la bonne normale jusqu’à {angle}.',
  'normals.hereGeneralNoError':
    'Votre M étire inégalement (Mᵀ M n’est pas un multiple de I), et pourtant sur ce maillage M n a la bonne direction en chaque sommet : les normales du cube sont des vecteurs propres de Mᵀ M, M étire donc le cube selon ses propres axes (et le tourne peut-être ensuite). Essayez la sphère.',
  'normals.hereEigen':
    'Votre M étire inégalement (Mᵀ M n’est pas un multiple de I), et pourtant sur ce maillage M n a la bonne direction en chaque sommet : toutes ses normales sont des vecteurs propres de Mᵀ M. Essayez la sphère.',
  'normals.hereNearlyEigen':
    'Votre M étire inégalement (Mᵀ M n’est pas un multiple de I), et pourtant sur ce maillage M n reste à moins de 0,005° de la bonne normale en chaque sommet : ses normales sont proches de vecteurs propres de Mᵀ M, sans en être.',
  'normals.hereSingular': 'Votre M est singulière : voir la comatrice, plus bas.',
  'normals.caseRotation': 'Une rotation R : R⁻¹ = Rᵀ, donc (R⁻¹)ᵀ = R et N = M.',
  'normals.caseUniform':
    'Une similitude s R : ((s R)⁻¹)ᵀ = R / s = M / s², N ∝ M : M n a la bonne direction mais pas la bonne longueur, et la normaliser (le fragment shader le fait) suffit.',
  'normals.caseTranslation':
    'Une translation déplace les points, pas les directions : une normale s’écrit (n, 0), avec w = 0, et la dernière colonne de la matrice 4×4 ne l’atteint jamais. Ici, les deux rendus sont déplacés de ∓{offset} : aucune des deux matrices des normales n’en dépend.',
  'normals.slideRemark':
    'La diapositive qualifie la transformation des normales de « triviale sur translation, rotation et scaling » : c’est tout à fait vrai pour une mise à l’échelle uniforme. Une échelle non uniforme comme (2 ; 0,5 ; 1) est déjà le cas général : c’est celui où le rendu de gauche se trompe.',
  'normals.codeHeading': 'Dans un shader, et dans three.js',
  'normals.glslLecture': 'GLSL, comme sur la diapositive',
  'normals.wNote':
    'Attention à la 4×4 : pour M = [A t ; 0 1], (M⁻¹)ᵀ = [A⁻ᵀ 0 ; −(A⁻¹t)ᵀ 1], dont la dernière ligne n’est pas (0 ; 0 ; 0 ; 1). Le uModel du rendu de droite (votre M déplacée de {offset}) a pour dernière ligne {row} ; à la flèche 1, normal.w = {w} et non 0 : gardez normal.xyz et normalisez-le (normalize(normal) tiendrait compte de w).',
  'normals.wNoteSingular':
    'Si la matrice Model est singulière, inverse() n’a pas de sens : GLSL donne un résultat indéfini (souvent des infinis ou des NaN).',
  'normals.glslFixed': 'GLSL, ce qu’il faut écrire',
  'normals.fixedWhy':
    'Une normale n’a besoin que de la partie 3×3, et inverse() à chaque sommet coûte cher : calculez la matrice des normales une fois sur le CPU et passez-la en uniform, comme le fait cette page.',
  'normals.glslUniform': 'L’uniform que reçoit le rendu de droite',
  'normals.threeCode': 'three.js',
  'normals.threeOwn':
    'Les matériaux de three.js ne s’en servent pas : à chaque image, ils calculent object.normalMatrix à partir de modelViewMatrix (la matrice View de la caméra fois matrixWorld) ; leurs normales et leurs lumières sont donc dans le repère de la caméra. Et pour un objet dont matrixWorld a un déterminant négatif, three.js inverse lui-même la face avant.',
  'normals.mirrorHeading': 'det M < 0 (un miroir), M singulière',
  'normals.mirrorNow': 'det M = {det} < 0 : M est un miroir.',
  'normals.mirrorNot': 'det M = {det} > 0 : pas de miroir. Essayez le préréglage « Miroir ».',
  'normals.mirrorSingular': 'det M = 0 : M est singulière (plus bas).',
  'normals.mirrorText':
    'N = (M⁻¹)ᵀ tourne toujours les normales vers l’extérieur : l’éclairage reste juste. Mais un miroir retourne chaque triangle : le sens trigonométrique vu de l’extérieur devient le sens horaire. Un moteur de rendu qui élimine les faces arrière élimine alors l’extérieur et montre l’intérieur de la moitié du fond, éclairé par derrière. Le remède : inverser la face avant quand det M < 0 (gl.frontFace(gl.CW)). three.js le fait lui-même quand matrixWorld a un déterminant négatif ; le shader de cette page reçoit M en uniform, three.js ne peut donc pas le savoir :',
  'normals.flip': 'Inverser la face avant quand det M < 0',
  'normals.mirrorFixed': 'Inversée : les deux rendus montrent l’extérieur.',
  'normals.mirrorUnfixed':
    'Non inversée : les deux rendus montrent l’intérieur du maillage, ses normales tournées à l’opposé de vous, dans l’ombre.',
  'normals.singularHeading': 'M singulière : la comatrice',
  'normals.singularNow':
    'M écrase le maillage sur un plan : M⁻¹ n’existe pas, (M⁻¹)ᵀ non plus. La comatrice C = det(M)·(M⁻¹)ᵀ, définie pour toute M (Mᵀ C = det(M) I), donne encore les bonnes directions : chaque normale va sur ± la normale du plan {plane} (ou sur 0), et le rendu de droite est éclairé comme une forme plate doit l’être. Par M, chaque normale reste dans le plan : fausse de 90°.',
  'normals.singularRank1':
    'M écrase le maillage sur une droite ou un point : même la comatrice est nulle, il ne reste aucune normale.',
  'normals.singularNot':
    'Quand M aplatit l’espace (det M = 0), (M⁻¹)ᵀ n’existe pas. La comatrice C = det(M)·(M⁻¹)ᵀ est définie pour toute M et donne les mêmes directions, au facteur det M près (inversées quand det M < 0). Essayez le préréglage « Aplatie ».',
  'normals.meshSphere': 'sphère',
  'normals.meshTorus': 'tore',
  'normals.meshCube': 'cube',
  'normals.meshTeapot': 'théière de l’Utah',
  'normals.controlsHeading': 'La matrice de modèle M',
  'normals.presets': 'Préréglages',
  'normals.presetStretch': 'Étirement (2 ; 0,5 ; 1)',
  'normals.presetShear': 'Cisaillement',
  'normals.presetRotation': 'Rotation (N = M)',
  'normals.presetUniform': 'Échelle uniforme (N ∝ M)',
  'normals.presetMirror': 'Miroir (det < 0)',
  'normals.presetFlat': 'Aplatie (det = 0)',
  'normals.modelIs':
    'M = K · Ry(θ) : le maillage tourne d’abord de θ autour de y, puis K le met à l’échelle (sa diagonale sx, sy, sz) et le cisaille (au-dessus de la diagonale : x′ = sx·x + xy·y + xz·z, y′ = sy·y + yz·z, z′ = sz·z).',
  'normals.scale': 'Échelles sx, sy, sz (diagonale de K)',
  'normals.shear': 'Cisaillements xy, xz, yz (au-dessus de la diagonale de K)',
  'normals.typeM': 'Saisir ou coller K comme matrice 3×3 (m)',
  'normals.mHint':
    'Une matrice saisie ici (le paramètre m de l’URL) l’emporte sur les échelles et les cisaillements : M = m · Ry(θ).',
  'normals.mWins':
    'K est la matrice saisie ci-dessous (m), qui l’emporte : les échelles et cisaillements ci-dessus ne servent pas tant que vous n’en changez pas un.',
  'normals.mesh': 'Maillage',
  'normals.arrows': 'Flèches n′ et t′',
};

export const messages: PageCatalog = { en, fr };

// its keys join the site's MessageKey (src/i18n): every t(key) is type-checked
declare module '../../i18n' {
  interface PageMessages extends Record<keyof typeof en, string> {}
}
