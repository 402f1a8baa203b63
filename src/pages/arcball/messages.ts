/** The ArcBall page's own strings, bundled with this page only (the site's shared ones are in src/i18n). */
import type { PageCatalog } from '../../i18n';

const en = {
  'arcball.object': 'Drag the object',
  'arcball.dragHint':
    'In the 3D view (not its screen inset), press on the object, inside the ball’s outline, and drag (a press on p₁’s or p₂’s handle moves it): each move turns the object by the rotation between the last two cursor positions. Outside the ball, the view turns.',
  'arcball.dragHintShoemake':
    'In the 3D view (not its screen inset), press on the object, inside the ball’s outline, and drag (a press on p₁’s or p₂’s handle moves it): Shoemake’s ArcBall turns the object from where you pressed to where the cursor is, by twice the arc between their points on the sphere, whatever the way; with the cursor back where you pressed, the object is back as it was. Outside the ball, the view turns.',
  'arcball.mode': 'A drag turns the object',
  'arcball.modeArcball': 'as an ArcBall: incremental rotations',
  'arcball.modeSpherical': 'as a spherical camera: (θ, φ) from the cursor',
  'arcball.q': 'Orientation q (x, y, z, w)',
  'arcball.zeroQ': 'The zero quaternion is no rotation: type a non-zero q. The last valid q is kept.',
  'arcball.reasonZero': 'expected a non-zero quaternion',
  'arcball.about': 'θ turns q about n = {axis}.',
  'arcball.nonUnit': '‖q‖ = {norm}: the object is turned by q/‖q‖.',
  'arcball.keyboard': 'Keyboard trackball',
  'arcball.keyboardHelp':
    'Focus it, then: arrows move the cursor (Shift: finer), Enter or Space presses and releases it, as a drag does.',
  'arcball.keyboardUp': 'Cursor at {p}, released: the arrows move it.',
  'arcball.keyboardDown': 'Cursor at {p}, pressed: the arrows turn the object.',
  'arcball.cursors': 'Two cursor positions, projected',
  'arcball.cursorsIntro':
    'p₁ and p₂ in the lecture’s screen units: the unit circle is the ball’s outline, y up. Drag their handles on the screen, or type them.',
  'arcball.p1': 'p₁ (x, y)',
  'arcball.p2': 'p₂ (x, y)',
  'arcball.onSphere': 'on the sphere (d < 1/√2)',
  'arcball.onHyperbola': 'on the hyperbola (d ≥ 1/√2)',
  'arcball.projected': '{name}: d = {d}, {branch}: q = {q}, {length}, normalized q̂ = {unit}.',
  'arcball.lengthOne': '‖q‖ = 1',
  'arcball.lengthLonger': '‖q‖ = {length} > 1',
  'arcball.rotation': 'R turns q̂₁ to q̂₂: {angle} about n = {axis}.',
  'arcball.rotationNone': 'p₁ and p₂ project on the same direction (‖q̂₁ × q̂₂‖ ≤ 10⁻⁹): R is the identity.',
  'arcball.algorithm': 'The slide’s algorithm, with the numbers',
  'arcball.algorithmNote':
    'The slide’s “rotation between vectors (q₁, q₂)” is taken between their directions: q₁ and q₂ are normalized first. On the sphere ‖q‖ = 1 already; on the hyperbola ‖q‖² = d² + 1/(4d²) ≥ 1: q is longer than 1 there, and of length 1 only at d = 1/√2, where the two surfaces meet.',
  'arcball.surfaceNote':
    'The sphere and the hyperbola meet at d = 1/√2 at the same height 1/√2: the surface has no step, and far from the ball it flattens towards the screen, so a cursor anywhere still turns the object.',
  'arcball.drift': 'The twist drift of a closed gesture',
  'arcball.driftIntro':
    'The cursor goes round a closed path and ends where it started. The ArcBall, move by move, does not bring the object back: it is left turned about the point that was under the cursor at the start. The spherical camera reads (θ, φ) from where the cursor is: it comes back exactly.',
  'arcball.gesture': 'Gesture',
  'arcball.gestureCircle': 'a circle about the centre',
  'arcball.gestureSquare': 'a square about the centre',
  'arcball.gestureLrl': 'left, right, left',
  'arcball.size': 'Size',
  'arcball.play': 'Play the gesture',
  'arcball.driftTable': 'The same gesture, three ways',
  'arcball.colWay': 'a drag turns the object',
  'arcball.colNow': 'turned so far, at t',
  'arcball.colEnd': 'left over at the end',
  'arcball.colAxis': 'about',
  'arcball.wayArcball': 'ArcBall (incremental)',
  'arcball.waySpherical': 'spherical (θ, φ)',
  'arcball.spherical':
    'Spherical camera at t: θ = {theta}, φ = {phi}. It has no roll: the screen’s vertical axis y, turned, stays in the screen’s vertical plane (it never leans left or right), wherever the cursor is.',
  'arcball.bySize': 'Larger loops, larger drift: the same gesture of size {sizes} leaves {angles}.',
  'arcball.bySizePlain': 'The same gesture of size {sizes} leaves {angles}.',
  'arcball.tradeOff':
    'The slide’s trade-off: the spherical camera (+) turns around an upright object and comes back, (−) misses a degree of freedom, the roll; the ArcBall (+) has no preferred axis and works with incremental rotations, (−) is less precise and drifts in twist on back-and-forth moves.',
  'arcball.invariance': 'No preferred axis',
  'arcball.invarianceIntro':
    'The same move p₁ → p₂ applied to two starting orientations: q, and q turned {angle} about x. The ArcBall works in screen space: both turn by the same rotation, whatever their orientation.',
  'arcball.invarianceResult': 'From q: {turn1}. From the other start: {turn2}. Difference: {diff} rad.',
  'arcball.turnAbout': '{angle} about {axis}',
  'arcball.turnNone': 'no rotation',
  'arcball.beyond': 'Beyond the slide',
  'arcball.shoemake':
    'Shoemake’s original ArcBall (1992) turns by twice the angle between the two points of the sphere (q = q̂₂ q̂₁*): a drag’s result depends only on its ends, so a closed gesture comes back exactly; this trackball turns by the angle itself, move by move, and drifts. The page’s third mode turns the object so: choose it in the card “Drag the object”.',
  'arcball.shoemakeSurface':
    'Shoemake’s mode here projects on the lecture’s sphere and hyperbola, as the ArcBall mode does, so that the two differ by the factor 2 alone. Shoemake’s paper takes the sphere only and puts a cursor outside the ball on its rim: there a cursor moving straight away from the ball no longer turns the object.',
  'arcball.threeArcball':
    ' (three.js) turns the camera about its target from where it was at the press, about the axis from the press’s point to the cursor’s on its own sphere and hyperbola (the lecture’s projection with an orthographic camera; with a perspective one, where the cursor’s ray meets that surface), by the larger of their angle and their distance over the radius (× rotateSpeed, 1): their angle on the sphere, half Shoemake’s turn, more off it (from (0, 0) to (2, 0): 122.4° against Shoemake’s 165.7°; to (3, 0): 178.4°, past his 173.6°); and with enableAnimations, on by default, a quick release leaves the camera spinning.',
  'arcball.threeTrackball':
    ' (three.js) turns the camera about its target once per update(), that is per frame, by the cursor’s move since the last frame: about the axis perpendicular to that move and to the line of sight, by an angle proportional to its length on the screen (no sphere), and keeps turning a little after the release unless staticMoving is set: incremental, it drifts as the lecture’s ArcBall does.',
  'arcball.modeShoemake': 'as Shoemake’s ArcBall (1992)',
  'arcball.wayShoemake': 'Shoemake (1992)',
  'arcball.shoemakeBack':
    'Shoemake’s ArcBall turns from the press to where the cursor is: with the cursor back at its start, the object is back exactly (what is left is at most 10⁻⁹ rad).',
  'arcball.shoemakeNotBack': 'Shoemake’s ArcBall turns from the press to where the cursor is: here it leaves {angle}.',
  'arcball.arcLabel': 'arc {angle}',
  'arcball.turnLabel': 'turn {angle}',
  'arcball.shoemakeDouble':
    'Shoemake’s mode: the arc from q̂₁ to q̂₂ on the sphere is {arc}; a drag from p₁ to p₂ turns the object by {turn} = 2 × {arc}, about the same axis n: q̂₁ is carried past q̂₂, as far again.',
  'arcball.shoemakeNone':
    'Shoemake’s mode: p₁ and p₂ project on the same direction (‖q̂₁ × q̂₂‖ ≤ 10⁻⁹): no arc, no axis; a drag from p₁ to p₂ does not turn the object.',
  'arcball.shoemakeHalfTurn':
    'Shoemake’s mode: the arc from q̂₁ to q̂₂ on the sphere is a right angle, {arc}; a drag from p₁ to p₂ turns the object by {turn} = 2 × {arc}, a half turn about n: q̂₁ is carried past q̂₂, as far again, to −q̂₁.',
  'arcball.shoemakePastHalfTurn':
    'Shoemake’s mode: the arc from q̂₁ to q̂₂ on the sphere is {arc}, more than a right angle; a drag from p₁ to p₂ turns the object by {turn} = 2 × {arc} about n, more than a half turn (w < 0): q̂₁ is carried past q̂₂, as far again, beyond −q̂₁.',
  'arcball.shoemakeTurn':
    'Shoemake’s mode: the arc from q̂₁ to q̂₂ on the sphere is {arc}; a drag from p₁ to p₂ turns the object by {turn}.',
  'arcball.legendTurn': 'in Shoemake’s mode: where the object’s turn carries q̂₁, twice the arc',
  'arcball.legend': 'Legend of the 3D view',
  'arcball.legendScreen': 'the screen’s disc: the ball’s outline, the unit circle',
  'arcball.legendSurface': 'the projection surface: sphere, then hyperbola',
  'arcball.legendP1': 'p₁ on the screen, and its projection q₁ on the surface',
  'arcball.legendP2': 'p₂ on the screen, and its projection q₂',
  'arcball.legendAxis': 'the axis n of R, and the arc from q̂₁ to q̂₂ on the unit sphere',
  'arcball.legendPath': 'the gesture’s cursor path, and the cursor at t',
  'arcball.screenInset': 'The screen (seen along −z)',
  'arcball.describe':
    'the ArcBall’s projection surface over the screen, p₁ = {p1} and p₂ = {p2} projected, R = {angle} about {axis}; the object at q = {q}',
} as const;

const fr: Record<keyof typeof en, string> = {
  'arcball.object': 'Faire tourner l’objet',
  'arcball.dragHint':
    'Dans la vue 3D (pas dans l’encart de l’écran), cliquez sur l’objet, à l’intérieur du contour de la boule, et faites glisser la souris (un clic sur la poignée de p₁ ou de p₂ la déplace) : chaque déplacement fait tourner l’objet de la rotation entre les deux dernières positions du curseur. Hors de la boule, c’est la vue qui tourne.',
  'arcball.dragHintShoemake':
    'Dans la vue 3D (pas dans l’encart de l’écran), cliquez sur l’objet, à l’intérieur du contour de la boule, et faites glisser la souris (un clic sur la poignée de p₁ ou de p₂ la déplace) : l’ArcBall de Shoemake fait tourner l’objet du point du clic jusqu’au curseur, du double de l’arc entre leurs points sur la sphère, quel que soit le chemin suivi ; quand le curseur revient au point du clic, l’objet retrouve son orientation de départ. Hors de la boule, c’est la vue qui tourne.',
  'arcball.mode': 'La souris fait tourner l’objet',
  'arcball.modeArcball': 'comme un ArcBall : rotations incrémentales',
  'arcball.modeSpherical': 'comme une caméra sphérique : (θ, φ) du curseur',
  'arcball.q': 'Orientation q (x, y, z, w)',
  'arcball.zeroQ': 'Le quaternion nul n’est pas une rotation : tapez un q non nul. Le dernier q valide est conservé.',
  'arcball.reasonZero': 'il faut un quaternion non nul',
  'arcball.about': 'θ fait tourner q autour de n = {axis}.',
  'arcball.nonUnit': '‖q‖ = {norm} : l’objet est tourné par q/‖q‖.',
  'arcball.keyboard': 'Trackball au clavier',
  'arcball.keyboardHelp':
    'Placez-vous sur ce bouton (touche Tab), puis : les flèches déplacent le curseur (avec Maj, à petits pas) ; Entrée ou Espace enfonce le bouton de la souris, puis le relâche : entre les deux, les flèches font tourner l’objet, comme la souris qu’on fait glisser.',
  'arcball.keyboardUp': 'Curseur en {p}, bouton relâché : les flèches le déplacent.',
  'arcball.keyboardDown': 'Curseur en {p}, bouton enfoncé : les flèches font tourner l’objet.',
  'arcball.cursors': 'Deux positions du curseur, projetées',
  'arcball.cursorsIntro':
    'p₁ et p₂ dans les unités d’écran du cours : le cercle unité est le contour de la boule, y vers le haut. Faites glisser leurs poignées sur l’écran, ou tapez-les.',
  'arcball.p1': 'p₁ (x, y)',
  'arcball.p2': 'p₂ (x, y)',
  'arcball.onSphere': 'sur la sphère (d < 1/√2)',
  'arcball.onHyperbola': 'sur l’hyperbole (d ≥ 1/√2)',
  'arcball.projected': '{name} : d = {d}, {branch} : q = {q}, {length}, normalisé q̂ = {unit}.',
  'arcball.lengthOne': '‖q‖ = 1',
  'arcball.lengthLonger': '‖q‖ = {length} > 1',
  'arcball.rotation': 'R amène q̂₁ sur q̂₂ : {angle} autour de n = {axis}.',
  'arcball.rotationNone': 'p₁ et p₂ se projettent sur la même direction (‖q̂₁ × q̂₂‖ ≤ 10⁻⁹) : R est l’identité.',
  'arcball.algorithm': 'L’algorithme du cours, avec les nombres',
  'arcball.algorithmNote':
    'La « rotation entre les vecteurs (q₁, q₂) » du cours se prend entre leurs directions : q₁ et q₂ sont d’abord normalisés. Sur la sphère, ‖q‖ = 1 déjà ; sur l’hyperbole, ‖q‖² = d² + 1/(4d²) ≥ 1 : q y est plus long que 1, et de longueur 1 seulement en d = 1/√2, là où les deux surfaces se raccordent.',
  'arcball.surfaceNote':
    'La sphère et l’hyperbole se raccordent en d = 1/√2 à la même hauteur 1/√2 : la surface n’a pas de marche, et loin de la boule elle s’aplatit vers l’écran, si bien qu’un curseur placé n’importe où fait encore tourner l’objet.',
  'arcball.drift': 'La dérive de twist d’un geste fermé',
  'arcball.driftIntro':
    'Le curseur parcourt un chemin fermé et revient à son point de départ. L’ArcBall, mouvement après mouvement, ne ramène pas l’objet : il reste tourné autour du point qui était sous le curseur au départ. La caméra sphérique lit (θ, φ) sur la position du curseur : elle revient exactement.',
  'arcball.gesture': 'Geste',
  'arcball.gestureCircle': 'un cercle autour du centre',
  'arcball.gestureSquare': 'un carré autour du centre',
  'arcball.gestureLrl': 'gauche, droite, gauche',
  'arcball.size': 'Taille',
  'arcball.play': 'Lancer le geste',
  'arcball.driftTable': 'Le même geste, de trois façons',
  'arcball.colWay': 'la souris fait tourner l’objet',
  'arcball.colNow': 'rotation déjà faite, à t',
  'arcball.colEnd': 'rotation résiduelle à la fin',
  'arcball.colAxis': 'autour de',
  'arcball.wayArcball': 'ArcBall (incrémental)',
  'arcball.waySpherical': 'sphérique (θ, φ)',
  'arcball.spherical':
    'Caméra sphérique à t : θ = {theta}, φ = {phi}. Elle n’a pas de roulis : l’axe vertical y de l’écran, une fois tourné, reste dans le plan vertical de l’écran (il ne penche ni à gauche ni à droite), où que soit le curseur.',
  'arcball.bySize':
    'Plus la boucle est grande, plus la dérive l’est : le même geste de taille {sizes} laisse {angles}.',
  'arcball.bySizePlain': 'Le même geste de taille {sizes} laisse {angles}.',
  'arcball.tradeOff':
    'Le compromis du cours : la caméra sphérique (+) tourne autour d’un objet bien orienté et revient, (−) il lui manque un degré de liberté, le roulis ; l’ArcBall (+) n’a pas d’axe privilégié et fonctionne par rotations incrémentales, (−) est moins précis et dérive en twist lors des mouvements aller-retour.',
  'arcball.invariance': 'Pas d’axe privilégié',
  'arcball.invarianceIntro':
    'Le même mouvement p₁ → p₂ appliqué à deux orientations de départ : q, et q tourné de {angle} autour de x. L’ArcBall agit dans l’espace de l’écran : les deux tournent de la même rotation, quelle que soit leur orientation.',
  'arcball.invarianceResult': 'Depuis q : {turn1}. Depuis l’autre départ : {turn2}. Écart : {diff} rad.',
  'arcball.turnAbout': '{angle} autour de {axis}',
  'arcball.turnNone': 'aucune rotation',
  'arcball.beyond': 'Au-delà du cours',
  'arcball.shoemake':
    'L’ArcBall original de Shoemake (1992) tourne du double de l’angle entre les deux points de la sphère (q = q̂₂ q̂₁*) : le résultat d’un cliquer-glisser ne dépend que de ses extrémités, et un geste fermé revient exactement ; ce trackball tourne de l’angle lui-même, mouvement après mouvement, et dérive. Le troisième mode de la page fait tourner l’objet ainsi : choisissez-le dans la carte « Faire tourner l’objet ».',
  'arcball.shoemakeSurface':
    'Le mode Shoemake projette ici sur la sphère et l’hyperbole du cours, comme le mode ArcBall, pour que les deux ne diffèrent que par le facteur 2. L’article de Shoemake ne prend que la sphère et ramène un curseur situé hors de la boule sur son bord : un curseur qui s’éloigne tout droit de la boule n’y fait plus tourner l’objet.',
  'arcball.threeArcball':
    ' (three.js) fait tourner la caméra autour de sa cible à partir de sa position au clic, autour de l’axe qui va du point du clic à celui du curseur sur sa propre sphère et sa propre hyperbole (la projection du cours avec une caméra orthographique ; avec une caméra perspective, là où le rayon du curseur rencontre cette surface), du plus grand de leur angle et de leur distance rapportée au rayon (× rotateSpeed, 1) : leur angle sur la sphère, la moitié de la rotation de Shoemake, davantage au-delà (de (0, 0) à (2, 0) : 122,4° contre 165,7° chez Shoemake ; jusqu’à (3, 0) : 178,4°, au-delà de ses 173,6°) ; et avec enableAnimations, activé par défaut, un relâchement rapide laisse la caméra tourner sur sa lancée.',
  'arcball.threeTrackball':
    ' (three.js) fait tourner la caméra autour de sa cible une fois par update(), c’est-à-dire à chaque image, du déplacement du curseur depuis l’image précédente : autour de l’axe perpendiculaire à ce déplacement et à la ligne de visée, d’un angle proportionnel à sa longueur à l’écran (sans sphère), et elle continue un peu de tourner après le relâchement, sauf si staticMoving est activé : incrémental, il dérive comme l’ArcBall du cours.',
  'arcball.modeShoemake': 'comme l’ArcBall de Shoemake (1992)',
  'arcball.wayShoemake': 'Shoemake (1992)',
  'arcball.shoemakeBack':
    'L’ArcBall de Shoemake tourne du point du clic jusqu’au curseur : le curseur revenu à son départ, l’objet revient exactement (il reste au plus 10⁻⁹ rad).',
  'arcball.shoemakeNotBack': 'L’ArcBall de Shoemake tourne du point du clic jusqu’au curseur : ici, il reste {angle}.',
  'arcball.arcLabel': 'arc {angle}',
  'arcball.turnLabel': 'rotation {angle}',
  'arcball.shoemakeDouble':
    'Mode Shoemake : l’arc de q̂₁ à q̂₂ sur la sphère mesure {arc} ; faire glisser la souris de p₁ à p₂ fait tourner l’objet de {turn} = 2 × {arc}, autour du même axe n : q̂₁ est emporté au-delà de q̂₂, d’autant encore.',
  'arcball.shoemakeNone':
    'Mode Shoemake : p₁ et p₂ se projettent sur la même direction (‖q̂₁ × q̂₂‖ ≤ 10⁻⁹) : ni arc ni axe ; faire glisser la souris de p₁ à p₂ ne fait pas tourner l’objet.',
  'arcball.shoemakeHalfTurn':
    'Mode Shoemake : l’arc de q̂₁ à q̂₂ sur la sphère est un angle droit, {arc} ; faire glisser la souris de p₁ à p₂ fait tourner l’objet de {turn} = 2 × {arc}, un demi-tour autour de n : q̂₁ est emporté au-delà de q̂₂, d’autant encore, jusqu’en −q̂₁.',
  'arcball.shoemakePastHalfTurn':
    'Mode Shoemake : l’arc de q̂₁ à q̂₂ sur la sphère mesure {arc}, plus qu’un angle droit ; faire glisser la souris de p₁ à p₂ fait tourner l’objet de {turn} = 2 × {arc} autour de n, plus d’un demi-tour (w < 0) : q̂₁ est emporté au-delà de q̂₂, d’autant encore, au-delà de −q̂₁.',
  'arcball.shoemakeTurn':
    'Mode Shoemake : l’arc de q̂₁ à q̂₂ sur la sphère mesure {arc} ; faire glisser la souris de p₁ à p₂ fait tourner l’objet de {turn}.',
  'arcball.legendTurn': 'en mode Shoemake : là où la rotation de l’objet emporte q̂₁, le double de l’arc',
  'arcball.legend': 'Légende de la vue 3D',
  'arcball.legendScreen': 'le disque de l’écran : le contour de la boule, le cercle unité',
  'arcball.legendSurface': 'la surface de projection : la sphère, puis l’hyperbole',
  'arcball.legendP1': 'p₁ sur l’écran, et sa projection q₁ sur la surface',
  'arcball.legendP2': 'p₂ sur l’écran, et sa projection q₂',
  'arcball.legendAxis': 'l’axe n de R, et l’arc de q̂₁ à q̂₂ sur la sphère unité',
  'arcball.legendPath': 'le chemin du curseur pendant le geste, et le curseur à t',
  'arcball.screenInset': 'L’écran (vu selon −z)',
  'arcball.describe':
    'la surface de projection de l’ArcBall au-dessus de l’écran, p₁ = {p1} et p₂ = {p2} projetés, R = {angle} autour de {axis} ; l’objet en q = {q}',
};

export const messages: PageCatalog = { en, fr };

declare module '../../i18n' {
  interface PageMessages extends Record<keyof typeof en, string> {}
}
