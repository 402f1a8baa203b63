/**
 * Les chaînes communes à toutes les pages, en français (les termes du cours) ; celles d’une page sont dans son
 * messages.ts. Mêmes clés que en.ts.
 */
import type { Messages } from './en';
import { LECTURE_SECTIONS_FR } from './sections';

export const fr: Messages = {
  'site.title': 'Rotations 3D — le cours en version interactive',
  'site.tagline':
    'Voir ce que dit le cours : chaque figure est reliée en direct aux valeurs numériques et aux formules du cours.',
  'site.gallery': 'Toutes les pages',
  'site.language': 'Langue',
  'site.footerDegrees':
    'Complément interactif du cours « Rotations » (informatique graphique 3D). Les calculs se font en radians ; ici, les angles sont en degrés, comme dans le cours.',
  'site.footer':
    'Complément interactif du cours « Rotations » (informatique graphique 3D). Les calculs se font en radians ; les angles s’affichent en degrés ou en radians (au choix, en haut de chaque page).',
  'site.conventions': 'Conventions',
  'site.angleUnit': 'Angles en',
  'site.degrees': '° — angles en degrés',
  'site.radians': 'rad — angles en radians',
  // le sélecteur d’affichage de l’en-tête (issue 23, point 4 : display=projector)
  'site.display': 'Affichage',
  'site.displayNormal': 'Écran',
  'site.displayProjector': 'Projecteur',
  'site.skip': 'Aller à la démo',
  'site.lectureOrder': 'Dans l’ordre du cours',
  'part.rotations': 'Représenter les rotations',
  'part.interpolation': 'Interpoler rotations et transformations',
  'part.transforms': 'Transformations, caméra, ArcBall et normales',
  'part.exercises': 'Exercices',
  'gallery.lecture': 'Cours : {section}',
  'gallery.forLecturers': 'Pour les enseignants',
  'gallery.lecturerTitle': 'Le cours, diapositive par diapositive',
  'gallery.lecturerGoal':
    'Chaque diapositive avec la page et l’état qui la montrent : à ouvrir, à intégrer dans vos diapositives ou à télécharger en figure ; un générateur de code d’intégration et l’API postMessage.',
  'gallery.apiTitle': 'Le module mathématique : référence de l’API (en anglais)',
  'gallery.apiGoal':
    'Chaque fonction de src/math et son interopérabilité avec three.js et gl-matrix, avec sa formule et ses conventions ; utilisable depuis votre page ou Node (npm run build:lib).',
  // the gallery's pictures (issue 27): what each shows, by page (src/gallery-pictures.ts)
  'gallery.alt.representations':
    'Une boîte tournée par une rotation (angles d’Euler XYZ 30°, 20°, 45°), ses axes tournés x′, y′, z′ sur les axes x, y, z du monde.',
  'gallery.alt.euler':
    'Trois anneaux de cardan imbriqués, orange, bleu et vert, qui tournent une boîte des angles d’Euler XYZ 30°, 60°, 20°.',
  'gallery.alt.axisAngle':
    'La formule de Rodrigues en flèches : l’axe n, un vecteur v décomposé le long de n et perpendiculairement à n, et v tourné de 80° autour de n en v′ sur son cercle.',
  'gallery.alt.quaternions':
    'Deux copies d’une boîte, tournées par q₁q₂ et par q₂q₁ : les deux mêmes quarts de tour, dans les deux ordres, donnent deux orientations.',
  'gallery.alt.interpolation':
    'Quatre sphères côte à côte, lerp de matrices, lerp d’Euler, LERP et SLERP, chacune avec une boîte à mi-chemin entre les deux mêmes orientations et son chemin tracé.',
  'gallery.alt.affine':
    'Quatre blocs à mi-chemin entre deux clés 4×4 : le lerp naïf presque aplati (det proche de 0), les 7 étapes du cours, rigide seulement, et le vissage autour de son axe.',
  'gallery.alt.transforms':
    'Une théière sous M₁ = TR et sous M₂ = RT : tournée sur place puis déplacée, ou déplacée puis emportée autour de l’origine le long d’un arc.',
  'gallery.alt.camera':
    'Le monde vu de l’extérieur : une caméra, avec ses axes droite, haut et arrière, qui regarde une petite maison, et en incrustation ce que voit la caméra.',
  'gallery.alt.arcball':
    'L’ArcBall : une sphère au-dessus du disque de l’écran, les points p₁ et p₂ sur elle et l’arc qui les relie, et l’écran vu le long de −z en incrustation.',
  'gallery.alt.normals':
    'Un même ellipsoïde dessiné deux fois avec ses flèches normales : normales transformées par M (faux) et par (M⁻¹)ᵀ (juste).',
  'gallery.alt.exercises':
    'La liste des exercices dans l’ordre du cours, groupés par partie, chacun avec le type de réponse attendu, et le nombre d’exercices résolus.',
  'gallery.alt.lecturer':
    'Les diapositives du cours dans l’ordre, chacune avec son titre, la page et l’état qui la montrent, et un petit aperçu vivant de la vue 3D.',
  'embed.copy': 'Copier le code d’intégration',
  'embed.compact': 'Compact (l’essentiel seulement, pour une diapositive 16:9)',
  'embed.copied': 'Code d’intégration copié dans le presse-papiers.',
  'embed.copyFailed': 'Copiez-le ici :',
  'figure.open': 'Télécharger la figure',
  'figure.png': 'La vue 3D en image (PNG), pour une diapositive',
  'figure.size': 'Taille',
  'figure.square': 'carrée',
  'figure.background': 'Fond',
  'figure.transparent': 'Transparent',
  'figure.white': 'Blanc',
  // issue 23, item 10 : la figure pour une diapositive sombre
  'figure.dark': 'Transparent, pour une diapositive sombre (traits et étiquettes clairs)',
  'figure.readout': 'Avec la formule principale à côté de la vue',
  'figure.downloadPng': 'Télécharger le PNG',
  'figure.formulas': 'Les formules affichées sur la page',
  'figure.formula': 'Formule',
  'figure.downloadSvg': 'Télécharger le SVG',
  'figure.downloadTex': 'Télécharger le TeX de toutes les formules (pour Beamer)',
  'figure.noFormulas': 'Aucune formule n’est affichée sur la page pour l’instant.',
  'figure.rendering': 'Rendu en cours…',
  'figure.typesetting': 'Composition en cours…',
  'figure.done': 'Fichier téléchargé : {file}',
  'figure.noWebgl':
    'Pas d’image : ce navigateur ne peut pas dessiner la vue 3D (WebGL n’est pas disponible). Les formules restent téléchargeables.',
  'figure.failed': 'La figure n’a pas pu être produite (la vue 3D a peut-être été interrompue) : réessayez.',
  'figure.needsNetwork':
    'Une formule en SVG, ou dans le PNG, demande le réseau : son compositeur (MathJax, 1,6 Mo) n’est pas gardé hors ligne. Le PNG (sans « Avec la formule principale à côté de la vue ») et le TeX marchent hors ligne.',
  'figure.svgFailed': 'Cette formule n’a pas pu être composée en SVG ({error}) ; son TeX reste téléchargeable.',
  'notice.ignored': 'Paramètre d’URL « {name} » ignoré : {reason}',
  'reason.number': 'il faut un nombre entre {min} et {max}',
  'reason.numbers': 'il faut {count} nombres entre {min} et {max}',
  'reason.oneOf': 'valeurs possibles : {allowed}',
  'reason.unknown': 'ce paramètre n’existe pas sur cette page',
  'reason.repeated': 'donné {count} fois : seule la première valeur est prise',
  'reason.messageValue':
    'il faut une chaîne, un nombre fini, un booléen ou un tableau de nombres finis (des tableaux imbriqués sont lus ligne par ligne)',
  'reason.messageState': 'il faut un objet de paramètres d’URL',
  'reason.siteOnly': 'réglé uniquement par l’URL de la page',
  // ?focus= (issue 23, la carte des diapositives) : les identifiants parmi lesquels choisir
  'reason.noCard': 'aucune carte de cette page ne s’appelle « {id} » ; ses cartes : {ids}',
  'notice.dismiss': 'Fermer',
  // issue 27, le site hors ligne (src/ui/offline.ts)
  'update.ready': 'Nouvelle version du site — rechargez la page pour l’utiliser.',
  'update.reload': 'Recharger',
  'notice.degreesInUrl':
    'Dans une URL, les angles sont en degrés, quelle que soit l’unité affichée : {name}={value}, c’est {typed}°, soit {rad} rad.',
  'notice.meantRadians': 'Vouliez-vous dire {typed} rad = {deg}° ?',
  'viewport.noWebgl':
    'Ce navigateur ne peut pas afficher la vue 3D (WebGL n’est pas disponible). Les valeurs et les formules restent disponibles.',
  'viewport.contextLost': 'La vue 3D a été interrompue par le pilote graphique ; elle redémarre d’elle-même.',
  'viewport.reset': 'Réinitialiser la vue',
  'viewport.label':
    'Vue 3D : {description}. Faites-la tourner à la souris, ou au clavier une fois sélectionnée : les flèches pour tourner, + et − pour zoomer, la touche Début (Home) pour revenir à la vue initiale.',
  'input.invalidNumber': '« {text} » n’est pas un nombre. Tapez des chiffres, par ex. 12,5.',
  'input.invalidRadians': '« {text} » n’est pas un angle en radians. Tapez par ex. 1,5708, pi/2 ou -π/4.',
  'input.mixedSeparators':
    '« {text} » : un nombre ou deux ? Les nombres sont séparés tantôt par des virgules, tantôt par des espaces : séparez-les tous de la même façon (1,5 ; 2 ; 3).',
  'input.thousands': '« {text} » : séparateur de milliers ou virgule décimale ? Écrivez 1000 ou 1,000.',
  'input.notFinite': 'Nombre trop grand pour le calcul : « {text} ».',
  'input.emptyEntry':
    'Il manque un nombre entre {before} et {after} dans « {text} » : tapez-le, ou retirez un séparateur.',
  'input.empty': 'Champ vide : tapez {expected} nombres.',
  'input.emptyOne': 'Champ vide : tapez un nombre.',
  'input.wrongCount': '{expected} nombres attendus, il y en a {count} : {read}.',
  'input.wrongCountComma':
    '{expected} nombres attendus, il y en a {count} : {read}. Une virgule suivie d’un chiffre sépare ici deux nombres : écrivez 0,3 seul entre deux séparateurs, ou 0.3.',
  'input.wrongCountOne': 'Un seul nombre attendu, il y en a {count} : {read}.',
  'input.wrongCountOneComma':
    'Un seul nombre attendu, il y en a {count} : {read}. Une virgule suivie d’un chiffre sépare ici deux nombres : écrivez 0.3.',
  'input.wrongCountMatrix3':
    '3 nombres attendus pour une ligne, ou 9 ou 16 pour une matrice entière ; il y en a {count} : {read}.',
  'input.wrongCountMatrix4':
    '4 nombres attendus pour une ligne, ou une matrice entière : 16 nombres, ou 9 (une 3×3 : la partie linéaire) ou 12 (une 3×4 : [R | t]) ; il y en a {count} : {read}.',
  'input.outOfRange': '{value} est hors limites : il faut une valeur entre {min} et {max}.',
  'input.pasteRefused': 'Collage refusé (le champ garde son texte) : « {text} ». {reason}',
  'input.radiansInDegrees': 'Ce champ attend des degrés : {text} rad, c’est {deg}°.',
  'input.degreesInRadians': 'Ce champ attend des radians : {text}°, c’est {rad} rad.',
  'input.sameAngle': '{typed}, c’est le même angle que {shown}.',
  'input.sameRotation':
    '{typed} sort de l’intervalle de {min} à {max} : on affiche la même rotation, avec {shown} ici et les autres valeurs ajustées.',
  'input.meantDegrees': 'Vouliez-vous dire {deg}° ({rad} rad) ?',
  'input.useDegrees': 'Prendre {deg}°',
  'input.meantRadians': 'Vouliez-vous dire {pi} rad = {deg}° ?',
  'input.useRadians': 'Prendre {pi} rad',
  'input.numbersHint': 'Séparez les nombres par des espaces ou des points-virgules ; virgule décimale : {example}',
  'input.radiansHint':
    'En radians, séparés par des espaces ou des points-virgules ; virgule décimale ; π s’écrit aussi pi : 1,5708 ; pi/4 ; -π/2',
  'input.row': 'Ligne {n}',
  'input.matrixHint':
    'Ligne par ligne, comme dans le cours : {example}. On peut coller une matrice entière dans n’importe quelle ligne, depuis MATLAB, numpy, Mathematica, un tableur, three.js ou gl-matrix.',
  'input.readLecture': '{count} nombres lus ligne par ligne, comme les écrit le cours.',
  'input.readNested': '{count} nombres lus ligne par ligne, d’après les lignes du texte.',
  'input.readNamedRows': '{count} nombres lus ligne par ligne, dans l’ordre où {name} les prend.',
  'input.readNamedColumns': '{count} nombres lus colonne par colonne, dans l’ordre où {name} les range.',
  'input.readChosenRows': '{count} nombres lus ligne par ligne, comme demandé.',
  'input.readChosenColumns': '{count} nombres lus colonne par colonne, comme demandé.',
  'input.readBlock': 'C’est une matrice 4×4 : on en garde le bloc 3×3 en haut à gauche.',
  'input.readLinear':
    'C’est une matrice 3×3 : elle devient la partie linéaire, sans translation (dernière ligne et dernière colonne de l’identité).',
  'input.readAffine': 'C’est une matrice 3×4 [R | t] : sa dernière ligne est 0 ; 0 ; 0 ; 1.',
  'input.readAsColumns': 'Les lire par colonnes',
  'input.readAsRows': 'Les lire par lignes',
  'input.value': 'valeur',
  'input.apply': 'Appliquer',
  'formula.scroll': 'Faites défiler vers la droite pour voir toute la formule →',
  'readout.lecture': 'Cours (lignes)',
  'readout.lectureWhy': 'Par lignes : chaque ligne est une ligne de la matrice, comme sur les diapositives.',
  'readout.threeSet': 'three.js Matrix{n}.set(…)',
  'readout.threeSetWhy': 'Par lignes : set() prend ses {count} arguments ligne par ligne, comme le cours.',
  'readout.threeElements': 'three.js .elements',
  'readout.threeElementsWhy':
    'Par colonnes : .elements range les coefficients colonne après colonne ; on y lit donc la transposée.',
  'readout.gl': 'tableau gl-matrix',
  'readout.glWhy': 'Par colonnes : gl-matrix (mat{n}.fromValues) range les matrices comme WebGL les attend.',
  'readout.glsl': 'constructeur GLSL',
  'readout.glslWhy': 'Par colonnes : mat{n}(…) prend ses arguments colonne par colonne.',
  'readout.layout': 'Disposition de la matrice',
  'readout.copy': 'Copier',
  'readout.copied': 'Copié.',
  'readout.copyWhat': 'Copier {what}',
  'readout.copyFailed': 'Non copié : sélectionnez le code et copiez-le.',
  'representations.title': 'Une rotation, toutes les notations',
  'representations.goal':
    'Saisissez ou faites varier n’importe quelle représentation — matrice, angles d’Euler (24 conventions), axe-angle, vecteur rotation, quaternion — et toutes les autres suivent.',
  'shared.eulerAngles': 'Angles d’Euler',
  'shared.convention': 'Convention',
  'shared.t': 't',
  'shared.plotAgainst': '{y} en fonction de {x}',
  'shared.stop': 'Arrêter',
  'euler.title': 'Angles d’Euler et blocage de cardan',
  'euler.goal':
    'Trois anneaux imbriqués font tourner l’objet ; quand l’angle intermédiaire atteint sa valeur singulière, deux anneaux s’alignent et un degré de liberté est perdu.',
  'quaternions.title': 'Quaternions : l’algèbre et les rotations',
  'quaternions.goal':
    'Multipliez 1, i, j, k et deux quaternions, faites tourner un vecteur par q v q*, et voyez pourquoi q et −q sont une seule rotation, ce que fait un q non unitaire, et comment retrouver q à partir de sa matrice.',
  'axis-angle.title': 'Axe-angle et Rodrigues',
  'axis-angle.goal':
    'Faites tourner un vecteur v d’un angle θ autour d’un axe n et regardez la formule de Rodrigues à l’œuvre : v∥, v⊥, n×v, ses trois termes et sa matrice ; puis la rotation qui amène un vecteur sur un autre, et son twist libre.',
  'interpolation.title': 'LERP ou SLERP',
  'interpolation.goal':
    'Matrice, Euler, LERP et SLERP côte à côte ; chemins sur la sphère, vitesse angulaire, plus court chemin.',
  'affine.title': 'Interpolation affine et décomposition polaire',
  'affine.goal': 'M = R D par SVD et par l’itération R ← ½(R + R⁻ᵀ) ; les sept étapes du cours.',
  'transforms.title': 'Ordre des transformations',
  'transforms.goal':
    'TR ou RT, tourner autour d’un point ou du barycentre d’un maillage, l’inverse de [sR t ; 0 1], et une même matrice passée à three.js, gl-matrix et GLSL.',
  'camera.title': 'La matrice View',
  'camera.goal': 'Cam = [right up back eye], View = Cam⁻¹ ; la caméra sphérique et son degré de liberté manquant.',
  'arcball.title': 'ArcBall',
  'arcball.goal': 'La projection sphère/hyperbole, la rotation entre deux points projetés, la dérive de twist.',
  'normals.title': 'Transformer les normales',
  'normals.goal':
    'Les normales transformées par M (faux) ou par (M⁻¹)ᵀ (juste), sous un changement d’échelle non uniforme et un cisaillement.',
  // the exercises' progress, shown by the gallery too
  'exercises.progressAll': '{solved} sur {total} résolus',
  'exercises.reset': 'Effacer la progression',
  'exercises.resetConfirm': 'Vraiment ? Appuyez de nouveau pour confirmer',
  'exercises.resetDone': 'Progression effacée.',
  'exercises.title': 'Exercices',
  'exercises.goal': 'Les exercices du cours et d’autres générés, corrigés à l’équivalence près, avec indices.',
  // note partielle (issue 27) : la note sur l’ensemble des exercices, montrée aussi par la galerie
  'exercises.scoreAll': 'Note sur l’ensemble des exercices (la meilleure de chacun) : {percent}.',
  ...LECTURE_SECTIONS_FR,
};
