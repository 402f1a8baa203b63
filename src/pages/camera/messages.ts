/** The camera page's own strings, bundled with this page only (the site's shared ones are in src/i18n). */
import type { PageCatalog } from '../../i18n';

const en = {
  'camera.controls': 'The camera',
  'camera.mode': 'The camera is set by',
  'camera.modeLookat': 'look-at: eye, target, up',
  'camera.modeSpherical': 'the spherical camera (θ, φ)',
  'camera.modeRoll': 'the spherical camera + roll',
  'camera.rollDropped':
    'The spherical camera has no roll: the camera’s roll of {roll} is dropped, and the picture turns back by as much. “The spherical camera + roll” keeps it.',
  'camera.eye': 'Eye',
  'camera.target': 'Target',
  'camera.up': 'Up',
  'camera.p': 'Point p (world)',
  'camera.radius': 'Radius',
  'camera.rollLabel': 'Roll',
  'camera.sphericalHint':
    'θ turns the eye about the target’s vertical (from +z towards +x), φ is its angle from +y ({horizon} on the horizon). Drag the small view to orbit.',
  'camera.yawPitchHint':
    'Yaw turns the camera’s front about the vertical through its eye ({quarterBack} looks along −z), pitch raises it, within ±{limit}. Drag the small view to turn the camera about its eye.',
  'camera.refused':
    '{why} The last camera is kept. The page’s own camera.lookAt (src/math, not three.js’s) says: “{math}”{libraries}',
  'camera.problemNonFinite': 'Every number must be finite.',
  'camera.problemSame': 'The eye is the target: the camera has no direction to look in.',
  'camera.problemZeroUp': 'up = 0 gives no up direction.',
  'camera.problemParallel': 'up is along the view direction: it cannot tell right from left.',
  'camera.reasonCamera': 'the camera does not exist: {why}',
  'camera.reasonRadius': 'expected a radius greater than 0',
  'camera.pNotFinite': 'p must be three finite numbers. The last p is kept.',
  'camera.stuck': 'The spherical camera is stuck',
  'camera.stuckIntro':
    'The house is badly oriented: tipped {tilt} about its own front axis. With θ and φ only, the camera’s up always leans towards +y: from the front, no θ, φ shows the house upright. The roll, the third angle, does.',
  'camera.presetFront': 'Its front, spherical',
  'camera.presetSide': 'Edge-on, spherical',
  'camera.presetUpright': 'Its front + roll',
  'camera.presetPole': 'φ = 0 (the pole)',
  'camera.presets': 'Named views',
  'camera.tilt': 'The house’s up on screen: {tilt} from the picture’s up.',
  'camera.tiltNone': 'The camera looks along the house’s up: it has no direction on screen.',
  'camera.tiltUpright': 'The house stands upright in the picture.',
  'camera.tiltSpherical':
    'The spherical camera cannot cancel it from here: the only upright views without roll look at the house edge-on (from the plane of y and its up).',
  'camera.tiltRoll': 'Roll {roll}: the third angle turns the picture about the view direction.',
  'camera.tiltPole': 'Here θ is the roll: θ = {theta} sets the house upright.',
  'camera.pole':
    'φ = {phi}: the eye is on the vertical through the target, and up y is along the view direction. θ no longer moves the eye: it turns the picture about the view direction, as the roll does. The picture shown is the limit as φ tends to {pole} at this θ.',
  'camera.poleRefusal': 'The page’s own camera.lookAt(eye, target, y) (src/math) refuses y here: “{math}”',
  'camera.nearPole':
    'Near the pole (φ = {phi}) a small move of the eye turns the picture a lot: θ and the roll almost become one angle.',
  'camera.matrices': 'Cam and View = Cam⁻¹',
  'camera.matricesIntro':
    'Cam’s columns are the camera’s axes and its eye in world coordinates, coloured like the arrows at the camera. View = Cam⁻¹: its rows are right, up, back, and its last column −Oᵀ eye.',
  'camera.product': 'Cam · View = I: largest difference from I {error} (View · Cam: {error2}).',
  'camera.identities': 'The lecture’s four identities',
  'camera.identitiesCheck': 'Largest difference of the eight: {error}.',
  'camera.point': 'The point p, world and view',
  'camera.pWorld': 'p in world coordinates: {p}',
  'camera.pView':
    'View · p = {pv}: p is {x} along right, {y} along up and {z} along back from the eye (the dashed path at the camera). {where}',
  'camera.pFront': 'z < 0: p is in front of the camera (it looks along −z).',
  'camera.pPlane':
    'z = 0: p is in the camera’s own plane, beside the eye, neither in front nor behind; the small view cannot show it.',
  'camera.pBehind': 'z > 0: p is behind the camera; the small view cannot show it.',
  'camera.pBack': 'Cam · (View · p) = {p}: back to p.',
  'camera.legend': 'Legend of the 3D views',
  'camera.legendRight': 'right: Cam’s first column',
  'camera.legendUp': 'up: Cam’s second column',
  'camera.legendBack': 'back: Cam’s third column (the camera looks along −back)',
  'camera.legendEye': 'eye: Cam’s fourth column',
  'camera.legendP': 'the world point; dashed at the camera, View · p walked along right, up, back from the eye',
  'camera.insetLabel': 'What the camera sees (View)',
  'camera.dragHint':
    'Drag the small view to orbit the camera (θ, φ; the yaw/pitch camera turns about its eye); drag outside it to turn the world view.',
  'camera.describe':
    'The world with the camera at eye {eye} looking at {target}; in the corner, what it sees: the house, the axes and p at view coordinates {pv}',
  // lookAt in three.js, gl-matrix and glm (cards/libraries.ts)
  'camera.libs': 'lookAt in three.js, gl-matrix and glm',
  'camera.libsIntro':
    'The camera’s eye, target and up (the look-at fields’, each number in full: typed ones stay as typed), given to three libraries. Each block is code to copy; under it, what it returns, as the library stores it (16 numbers, column by column), then as a matrix, and what it is for this page.',
  'camera.libsThree': 'three.js',
  'camera.libsGlMatrix': 'gl-matrix',
  'camera.libsGlm': 'glm (C++)',
  'camera.libsStored': '{expr}, as stored (column-major, one column a line), and as a matrix',
  'camera.libsThreeNote':
    'camera.lookAt(target) turns the camera itself (its quaternion) so that its −z looks at the target: it sets the camera’s world rotation, Cam’s, not View. three.js keeps both: camera.matrixWorld is Cam, camera.matrixWorldInverse is View. On an object that is not a camera (nor a light), Object3D.lookAt turns its +z towards the target instead.',
  'camera.libsMatrix4Note':
    'new Matrix4().lookAt(eye, target, up) builds a rotation only: right, up, back as its columns (back = eye − target normalized), no translation.',
  'camera.libsGlMatrixNote':
    'mat4.lookAt(out, eye, center, up) writes View into out, a Float32Array, column after column: out[12], out[13], out[14] are its translation −Oᵀ eye. Read as rows, the 16 numbers would be Viewᵀ.',
  'camera.libsGlmNote':
    'glm::lookAt(eye, center, up) returns View (right-handed, as OpenGL), in floats; glm::mat4 is column-major too: m[3] is the translation column, m[3][0] = −dot(right, eye). glm is not run here: its formula is checked in the tests.',
  'camera.libsIsView': '{expr} is the page’s View (largest difference {error}).',
  'camera.libsIsCam': '{expr} is the page’s Cam (largest difference {error}).',
  'camera.libsIsRotation':
    '{expr} is Cam’s rotation only: Cam with its eye column replaced by 0 (largest difference {error}).',
  'camera.libsIsIdentity':
    '{expr} is the identity: gl-matrix returns it when eye and center are closer than its EPSILON ({epsilon}) in x, y and z. The page’s View differs from it by {error}.',
  'camera.libsIsNone': '{expr} is neither Cam nor View (largest difference from View {error}).',
  'camera.libsSingular': 'Where the page refuses, the libraries do not:',
  'camera.libsThreeNudges':
    'three.js never throws: Matrix4.lookAt looks along +z when eye = target, nudges the direction by 0.0001 when up × back = 0, and returns a matrix anyway (with up = 0, its right and up are 0).',
  'camera.libsGlMatrixIdentity': 'gl-matrix returns the identity: eye and center are within its EPSILON.',
  'camera.libsGlMatrixZeroRows':
    'gl-matrix returns View with zero right and up rows: up × back = 0, and it sets a vector of length 0 to 0.',
  'camera.libsGlmNaN': 'glm divides by zero: normalize of a zero vector fills the matrix with NaN, and no error.',
  'camera.libsRounding':
    '{library} computes from |up × back| = {cross}, rounding noise, not 0: it returns a matrix, its right the noise’s direction.',
  // issue 26: the yaw/pitch (first-person) camera
  'camera.modeYawPitch': 'yaw/pitch: first-person',
  'camera.yawLabel': 'Yaw',
  'camera.pitchLabel': 'Pitch',
  'camera.rollDroppedYawPitch':
    'The yaw/pitch camera has no roll: the camera’s roll of {roll} is dropped, and the picture turns back by as much.',
  'camera.pitchHeld': 'Pitch {typed} is beyond the limit: the camera is held at {limit}.',
  'camera.pitchLimitWhy':
    'Why {limit}: at ±{pole} front would be along up = y, and lookAt’s right = normalize(up × back) would have no direction (up × back = 0: the lecture’s poles, where lookAt refuses up). Here |up × back| = cos(pitch) = {cross}.',
  'camera.yawPitch': 'The yaw/pitch camera and the spherical one',
  'camera.yawPitchIntro':
    'The spherical camera turns about its target: θ, φ move its eye on a sphere, and it keeps looking at the target. The yaw/pitch camera of first-person games (LearnOpenGL) turns about its eye: yaw and pitch turn its front, View = lookAt(eye, eye + front, y), and its target moves: here eye + radius · front, Radius ahead (the same View), so that the Radius shown is its distance to its target, as in every mode.',
  'camera.outOfSight':
    'Nothing of the scene is in sight: the house, the axes and p are all outside what the camera sees, so the small view is blank. It looks away from them.',
  'camera.yawPitchAlongY':
    'It looks along ±y, where front has no yaw of its own: the yaw is its limit, read from the camera’s right (−sin yaw, 0, cos yaw), still yaw = {quarterBack} − θ.',
  'camera.yawPitchBeyond':
    'Pitch {pitch} is beyond the yaw/pitch camera’s ±{limit}: switched to it, this camera is held at {held}, and that is said there.',
  'camera.yawPitchHandedOver':
    'Pitch {typed} is held at {limit} here; the spherical camera can look along ±y: switched to it, it takes pitch {pitch}, θ = {theta}, φ = {phi}.',
  'camera.yawPitchFront':
    'front = (cos yaw cos pitch, sin pitch, sin yaw cos pitch); yaw = {quarterBack} looks along −z.',
  'camera.yawPitchNow':
    'This camera looks along front = {front}: yaw {yaw}, pitch {pitch}. From the same eye, looking the same way, the spherical camera has θ = {theta}, φ = {phi}: yaw = {quarterBack} − θ and pitch = φ − {quarter}.',
  'camera.yawPitchRoll':
    'Neither has a roll: both keep the picture’s up leaning towards +y. “The spherical camera + roll” adds the third angle.',
};

const fr: Record<keyof typeof en, string> = {
  'camera.controls': 'La caméra',
  'camera.mode': 'La caméra est donnée par',
  'camera.modeLookat': 'look-at : œil, cible, haut (up)',
  'camera.modeSpherical': 'la caméra sphérique (θ, φ)',
  'camera.modeRoll': 'la caméra sphérique + roulis',
  'camera.rollDropped':
    'La caméra sphérique n’a pas de roulis : le roulis de {roll} est abandonné, et l’image tourne d’autant en sens inverse. « La caméra sphérique + roulis » le conserve.',
  'camera.eye': 'Œil (eye)',
  'camera.target': 'Cible (target)',
  'camera.up': 'Haut (up)',
  'camera.p': 'Point p (monde)',
  'camera.radius': 'Rayon',
  'camera.rollLabel': 'Roulis',
  'camera.sphericalHint':
    'θ fait tourner l’œil autour de la verticale de la cible (de +z vers +x), φ est son angle depuis +y ({horizon} à l’horizon). Faites glisser la petite vue pour faire tourner la caméra autour de la cible.',
  'camera.yawPitchHint':
    'Le lacet fait tourner l’avant de la caméra autour de la verticale de son œil ({quarterBack} regarde selon −z), le tangage le relève, dans ±{limit}. Faites glisser la petite vue pour faire tourner la caméra autour de son œil.',
  'camera.refused':
    '{why} La caméra précédente est conservée. Le camera.lookAt de la page (src/math, pas celui de three.js) répond : « {math} »{libraries}',
  'camera.problemNonFinite': 'Tous les nombres doivent être finis.',
  'camera.problemSame': 'L’œil est confondu avec la cible : la caméra n’a pas de direction de visée.',
  'camera.problemZeroUp': 'up = 0 ne donne aucune direction vers le haut.',
  'camera.problemParallel':
    'up est colinéaire à la direction de visée : il ne permet plus de distinguer la droite de la gauche.',
  'camera.reasonCamera': 'la caméra n’existe pas : {why}',
  'camera.reasonRadius': 'il faut un rayon strictement positif',
  'camera.pNotFinite': 'p doit être donné par trois nombres finis. Le p précédent est conservé.',
  'camera.stuck': 'La caméra sphérique est bloquée',
  'camera.stuckIntro':
    'La maison est mal orientée : penchée de {tilt} autour de son propre axe avant. Avec θ et φ seuls, le haut de la caméra penche toujours vers +y : de face, aucun θ, φ ne montre la maison droite. Le roulis, le troisième angle, y parvient.',
  'camera.presetFront': 'De face, sphérique',
  'camera.presetSide': 'De profil, sphérique',
  'camera.presetUpright': 'De face + roulis',
  'camera.presetPole': 'φ = 0 (le pôle)',
  'camera.presets': 'Vues prédéfinies',
  'camera.tilt': 'Le haut de la maison à l’écran : {tilt} par rapport au haut de l’image.',
  'camera.tiltNone': 'La caméra regarde dans l’axe du haut de la maison : il n’a pas de direction à l’écran.',
  'camera.tiltUpright': 'La maison est droite dans l’image.',
  'camera.tiltSpherical':
    'D’ici, la caméra sphérique ne peut pas la redresser : les seules vues droites sans roulis regardent la maison par la tranche (depuis le plan de y et de son haut).',
  'camera.tiltRoll': 'Roulis {roll} : le troisième angle fait tourner l’image autour de la direction de visée.',
  'camera.tiltPole': 'Ici, θ est le roulis : avec θ = {theta}, la maison est droite.',
  'camera.pole':
    'φ = {phi} : l’œil est sur la verticale de la cible, et up = y est colinéaire à la direction de visée. θ ne déplace plus l’œil : il fait tourner l’image autour de la direction de visée, comme le roulis. L’image montrée est la limite quand φ tend vers {pole}, pour ce θ.',
  'camera.poleRefusal': 'Le camera.lookAt(eye, target, y) de la page (src/math) refuse y ici : « {math} »',
  'camera.nearPole':
    'Près du pôle (φ = {phi}), un petit déplacement de l’œil fait beaucoup tourner l’image : θ et le roulis deviennent presque un seul angle.',
  'camera.matrices': 'Cam et View = Cam⁻¹',
  'camera.matricesIntro':
    'Les colonnes de Cam sont les axes de la caméra et son œil en coordonnées monde, de la couleur des flèches de la caméra. View = Cam⁻¹ : ses lignes sont right, up, back, et sa dernière colonne −Oᵀ eye.',
  'camera.product': 'Cam · View = I : plus grand écart à I {error} (View · Cam : {error2}).',
  'camera.identities': 'Les quatre identités du cours',
  'camera.identitiesCheck': 'Plus grand écart des huit : {error}.',
  'camera.point': 'Le point p, monde et vue',
  'camera.pWorld': 'p en coordonnées monde : {p}',
  'camera.pView':
    'View · p = {pv} : p est à {x} selon right, {y} selon up et {z} selon back depuis l’œil (le chemin en pointillés à la caméra). {where}',
  'camera.pFront': 'z < 0 : p est devant la caméra (elle regarde selon −z).',
  'camera.pPlane':
    'z = 0 : p est dans le plan de la caméra, à côté de l’œil, ni devant ni derrière ; la petite vue ne peut pas le montrer.',
  'camera.pBehind': 'z > 0 : p est derrière la caméra ; la petite vue ne peut pas le montrer.',
  'camera.pBack': 'Cam · (View · p) = {p} : on retrouve p.',
  'camera.legend': 'Légende des vues 3D',
  'camera.legendRight': 'right : première colonne de Cam',
  'camera.legendUp': 'up : deuxième colonne de Cam',
  'camera.legendBack': 'back : troisième colonne de Cam (la caméra regarde selon −back)',
  'camera.legendEye': 'eye : quatrième colonne de Cam',
  'camera.legendP':
    'le point du monde ; en pointillés à la caméra, View · p parcouru selon right, up, back depuis l’œil',
  'camera.insetLabel': 'Ce que voit la caméra (View)',
  'camera.dragHint':
    'Faites glisser la petite vue pour faire tourner la caméra (θ, φ ; la caméra lacet/tangage tourne autour de son œil) ; ailleurs, vous tournez la vue du monde.',
  'camera.describe':
    'Le monde avec la caméra en {eye} qui regarde {target} ; dans le coin, ce qu’elle voit : la maison, les axes et p en coordonnées vue {pv}',
  // lookAt dans three.js, gl-matrix et glm (cards/libraries.ts)
  'camera.libs': 'lookAt dans three.js, gl-matrix et glm',
  'camera.libsIntro':
    'L’œil, la cible et le haut de la caméra (ceux des champs look-at, chaque nombre en entier : ceux que vous avez tapés restent tels quels), donnés à trois bibliothèques. Chaque bloc est du code à copier ; dessous, ce qu’il renvoie, tel que la bibliothèque le stocke (16 nombres, colonne par colonne), puis sous forme de matrice, et ce que c’est pour cette page.',
  'camera.libsThree': 'three.js',
  'camera.libsGlMatrix': 'gl-matrix',
  'camera.libsGlm': 'glm (C++)',
  'camera.libsStored': '{expr}, tel que stocké (par colonnes, une colonne par ligne), et sous forme de matrice',
  'camera.libsThreeNote':
    'camera.lookAt(target) fait tourner la caméra elle-même (son quaternion) pour que son −z vise la cible : il fixe la rotation de la caméra dans le monde, celle de Cam, pas View. three.js garde les deux : camera.matrixWorld est Cam, camera.matrixWorldInverse est View. Sur un objet qui n’est ni une caméra ni une lumière, Object3D.lookAt tourne au contraire son +z vers la cible.',
  'camera.libsMatrix4Note':
    'new Matrix4().lookAt(eye, target, up) ne construit qu’une rotation : right, up, back en colonnes (back = eye − target normalisé), sans translation.',
  'camera.libsGlMatrixNote':
    'mat4.lookAt(out, eye, center, up) écrit View dans out, un Float32Array, colonne après colonne : out[12], out[13], out[14] sont sa translation −Oᵀ eye. Lus comme des lignes, les 16 nombres donneraient Viewᵀ.',
  'camera.libsGlmNote':
    'glm::lookAt(eye, center, up) renvoie View (repère direct, comme OpenGL), en float ; glm::mat4 est lui aussi stocké par colonnes : m[3] est la colonne de translation, m[3][0] = −dot(right, eye). glm n’est pas exécuté ici : sa formule est vérifiée dans les tests.',
  'camera.libsIsView': '{expr} est la View de la page (plus grand écart {error}).',
  'camera.libsIsCam': '{expr} est la Cam de la page (plus grand écart {error}).',
  'camera.libsIsRotation':
    '{expr} n’est que la rotation de Cam : Cam dont la colonne eye est remplacée par 0 (plus grand écart {error}).',
  'camera.libsIsIdentity':
    '{expr} est l’identité : gl-matrix la renvoie quand eye et center sont plus proches que son EPSILON ({epsilon}) en x, y et z. La View de la page en diffère de {error}.',
  'camera.libsIsNone': '{expr} n’est ni Cam ni View (plus grand écart à View {error}).',
  'camera.libsSingular': 'Là où la page refuse, les bibliothèques ne refusent pas :',
  'camera.libsThreeNudges':
    'three.js ne lève jamais d’erreur : Matrix4.lookAt regarde selon +z quand eye = target, décale la direction de 0,0001 quand up × back = 0, et renvoie quand même une matrice (avec up = 0, son right et son up sont nuls).',
  'camera.libsGlMatrixIdentity': 'gl-matrix renvoie l’identité : eye et center sont à moins de son EPSILON.',
  'camera.libsGlMatrixZeroRows':
    'gl-matrix renvoie une View dont les lignes right et up sont nulles : up × back = 0, et il met à 0 un vecteur de longueur 0.',
  'camera.libsGlmNaN': 'glm divise par zéro : normaliser un vecteur nul remplit la matrice de NaN, sans erreur.',
  'camera.libsRounding':
    '{library} calcule avec |up × back| = {cross}, un bruit d’arrondi, pas 0 : il renvoie une matrice, dont le right suit la direction de ce bruit.',
  // issue 26 : la caméra lacet/tangage (à la première personne)
  'camera.modeYawPitch': 'lacet/tangage : à la première personne',
  'camera.yawLabel': 'Lacet',
  'camera.pitchLabel': 'Tangage',
  'camera.rollDroppedYawPitch':
    'La caméra lacet/tangage n’a pas de roulis : le roulis de {roll} est abandonné, et l’image tourne d’autant en sens inverse.',
  'camera.pitchHeld': 'Le tangage {typed} dépasse la limite : la caméra est maintenue à {limit}.',
  'camera.pitchLimitWhy':
    'Pourquoi {limit} : à ±{pole}, front serait colinéaire à up = y, et le right = normalize(up × back) de lookAt n’aurait plus de direction (up × back = 0 : les pôles du cours, où lookAt refuse up). Ici |up × back| = cos(tangage) = {cross}.',
  'camera.yawPitch': 'La caméra lacet/tangage et la caméra sphérique',
  'camera.yawPitchIntro':
    'La caméra sphérique tourne autour de sa cible : θ, φ déplacent son œil sur une sphère, et elle regarde toujours la cible. La caméra lacet/tangage des jeux à la première personne (LearnOpenGL) tourne autour de son œil : le lacet et le tangage font tourner son vecteur front, View = lookAt(eye, eye + front, y), et sa cible se déplace : ici eye + rayon · front, à la distance Rayon (la même View), pour que le Rayon affiché soit sa distance à sa cible, comme dans chaque mode.',
  'camera.outOfSight':
    'Rien de la scène n’est en vue : la maison, les axes et p sont tous hors de ce que voit la caméra, d’où la petite vue vide. Elle regarde ailleurs.',
  'camera.yawPitchAlongY':
    'Elle regarde selon ±y, où front n’a pas de lacet propre : le lacet est sa limite, lu sur le right de la caméra (−sin lacet, 0, cos lacet), toujours lacet = {quarterBack} − θ.',
  'camera.yawPitchBeyond':
    'Le tangage {pitch} dépasse les ±{limit} de la caméra lacet/tangage : en passant à elle, cette caméra est maintenue à {held}, et c’est dit.',
  'camera.yawPitchHandedOver':
    'Le tangage {typed} est maintenu ici à {limit} ; la caméra sphérique peut regarder selon ±y : en passant à elle, elle prend le tangage {pitch}, θ = {theta}, φ = {phi}.',
  'camera.yawPitchFront':
    'front = (cos lacet cos tangage, sin tangage, sin lacet cos tangage) ; un lacet de {quarterBack} regarde selon −z.',
  'camera.yawPitchNow':
    'Cette caméra regarde selon front = {front} : lacet {yaw}, tangage {pitch}. Du même œil, dans la même direction, la caméra sphérique a θ = {theta}, φ = {phi} : lacet = {quarterBack} − θ et tangage = φ − {quarter}.',
  'camera.yawPitchRoll':
    'Aucune des deux n’a de roulis : le haut de l’image penche toujours vers +y. « La caméra sphérique + roulis » ajoute le troisième angle.',
};

export const messages: PageCatalog = { en, fr };

// its keys join the site's MessageKey (src/i18n): every t(key) is type-checked
declare module '../../i18n' {
  interface PageMessages extends Record<keyof typeof en, string> {}
}
