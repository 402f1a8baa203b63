/** The axis-angle page's own strings, bundled with this page only (the site's shared ones are in src/i18n). */
import type { PageCatalog } from '../../i18n';

const en = {
  'axis-angle.rotation': 'Rotation (n, θ) of a vector v',
  'axis-angle.axis': 'Axis n',
  'axis-angle.v': 'Vector v',
  'axis-angle.zeroAxis': 'The zero vector has no direction: type a non-zero axis. The last valid axis is kept.',
  'axis-angle.zeroV': 'v = 0 stays 0 under every rotation: type a non-zero vector. The last valid v is kept.',
  'axis-angle.zeroU': 'The zero vector has no direction: u₁ and u₂ must be non-zero. The last valid value is kept.',
  'axis-angle.reasonZero': 'expected a non-zero vector (the zero vector has no direction)',
  'axis-angle.axisNormalized': 'The axis {typed} has length {length}: it is normalized for you, n = {n}.',
  'axis-angle.uNormalized': '{typed} has length {length}: normalized for you to {unit}.',
  'axis-angle.identity': 'θ = {angle}: the identity. v′ = v, and the axis means nothing: every n gives R = I.',
  'axis-angle.halfTurn':
    'θ = {angle}: a half turn. n and −n give the same rotation, R = 2 n nᵀ − I is symmetric, and v′ = 2 v∥ − v: v⊥ is reversed.',
  'axis-angle.view': 'The 3D view shows',
  'axis-angle.viewParts': 'v taken apart: v∥, v⊥, n×v',
  'axis-angle.viewTerms': 'the formula’s three terms, tip to tail',
  'axis-angle.viewBetween': 'the rotation from u₁ to u₂',
  'axis-angle.legend': 'Legend of the 3D view',
  'axis-angle.legendN': 'the unit axis; the black line through the origin',
  'axis-angle.legendV': 'the vector turned',
  'axis-angle.legendPar': '(v·n) n, the part along the axis: it stays',
  'axis-angle.legendPerp': 'v − v∥, the part that turns',
  'axis-angle.legendCross': 'v⊥ turned 90° about n (n×v = n×v⊥)',
  'axis-angle.legendPrime': 'v turned by θ: its tip stays on the dashed circle',
  'axis-angle.legendTerm0': 'first term, along v',
  'axis-angle.legendTerm1': 'second term, from the tip of the first',
  'axis-angle.legendTerm2': 'third term, along n: the three end at v′',
  'axis-angle.legendSum': 'the sum of the three terms',
  'axis-angle.legendU1': 'the vector to move (the dot carried by the object)',
  'axis-angle.legendU2': 'where u₁ must go',
  'axis-angle.legendMinAxis': 'the axis of the smallest rotation',
  'axis-angle.scale': 'Drawn at {scale} × true size, so that v can be seen; the numbers are true.',
  'axis-angle.termsScale':
    'The sum drawn ×{scale} and centred in the view, so that the three terms can be told apart; the numbers are true.',
  'axis-angle.dragHint': 'Drag the tips of u₁ and u₂ on the sphere, or type them below.',
  'axis-angle.axesCircle': 'possible axes',
  'axis-angle.describe': 'v = {v} turned {angle} about n = {n}, to v′ = {prime}',
  'axis-angle.describeBetween': 'u₁ = {u1} taken to u₂ = {u2}: {angle} about n = {n}, then ψ = {twist} about u₂',
  'axis-angle.formula': 'Rodrigues’ formula, live',
  'axis-angle.derivationIntro':
    'The lecture’s derivation: split v along n; only v⊥ turns, in the plane perpendicular to n.',
  'axis-angle.formulaIntro': 'Expanding v⊥ = v − (v·n) n gives Rodrigues’ formula:',
  'axis-angle.coefficients':
    'θ = {angle}: cos θ = {cos}, sin θ = {sin}, 1 − cos θ = {oneMinusCos}. With v·n = {dot}, (1 − cos θ)(v·n) = {k}.',
  'axis-angle.matrix': 'The matrix R(n, θ)',
  'axis-angle.rv': 'R v = {rv} and v′ = {prime}: the same vector (difference {diff}).',
  'axis-angle.k2Intro': 'K is the cross product by n (K v = n × v); its square is the projection n nᵀ minus I:',
  'axis-angle.slip':
    'A slip to watch: the slide “Axe Angle en Matrice” labels the n nᵀ matrix K² under its brace, and the summary slide writes R = cos θ I + sin θ K + (1 − cos θ) K². But K² = n nᵀ − I (here to {error}), so the two right writings are cos θ I + sin θ K + (1 − cos θ) n nᵀ and I + sin θ K + (1 − cos θ) K², the same matrix (here to {diff}). The slides’ mix is R − (1 − cos θ) I, a rotation only at θ = 0 (its determinant here: {det}).',
  'axis-angle.equivalences': 'One rotation, several (n, θ)',
  'axis-angle.same':
    '(n, θ) = ({n}, {angle}), (−n, −θ) = ({minusN}, {minusAngle}) and (n, {plus}) are the same rotation: their matrices differ by {diff1} and {diff2}.',
  'axis-angle.canonical': 'With θ from 0 to {half}: ({n}, {angle}).',
  'axis-angle.canonicalIdentity': 'θ is a whole number of turns: the identity, whatever the axis.',
  'axis-angle.specialCases':
    'Besides these writings, two cases: at θ = 0 every axis gives the identity (the axis means nothing); at θ = 180°, n and −n give the same half turn.',
  'axis-angle.presets': 'Named cases',
  'axis-angle.presetAngle': 'θ = {angle}',
  'axis-angle.useOpposite': 'Write it (−n, −θ)',
  'axis-angle.useOtherTurn': 'Write it θ = {angle}',
  'axis-angle.between': 'Rotation between two vectors u₁ → u₂',
  'axis-angle.betweenIntro':
    'The lecture’s example: the rotation that takes u₁ to u₂, about n = u₁×u₂/‖u₁×u₂‖ by θ = arccos(u₁·u₂).',
  'axis-angle.twistHint':
    'ψ: a twist about u₂ after that rotation, which the lecture leaves free. The object spins; the image of u₁ stays on u₂.',
  'axis-angle.presetNearlyOpposite': 'nearly opposite',
  'axis-angle.presetNearlyParallel': 'nearly parallel',
  'axis-angle.caseEqual':
    'u₁ and u₂ point the same way: u₁ × u₂ = 0 (to 10⁻¹²), so the slide’s n is 0/0. No turn is needed (θ = 0) and any axis will do: the app gives the identity (to 10⁻¹² rad).',
  'axis-angle.caseOpposite':
    'u₁ and u₂ point opposite ways: u₁ × u₂ = 0 again (to 10⁻¹²), but now θ = 180°, and every axis perpendicular to u₁ gives a smallest rotation: the dashed circle of possible axes. The app picks n = {n}.',
  'axis-angle.caseNearlyOpposite':
    'Nearly opposite (θ = {angle}): n = u₁×u₂/‖u₁×u₂‖ is decided by the tiny part of u₂ off −u₁. Move u₂ a hair and n swings anywhere round the dashed circle of axes perpendicular to u₁.',
  'axis-angle.caseNearlyParallel': 'Nearly parallel (θ = {angle}): see below how many digits arccos loses.',
  'axis-angle.digits':
    'θ in radians: arccos(u₁·u₂) = {acos}; atan2(‖u₁×u₂‖, u₁·u₂) = {atan2} (on u₁ and u₂ as given, not normalized: the reference); the app: {app}. arccos differs from the reference by {relative} (relative): {verdict}',
  'axis-angle.digitsNone': 'no more than rounding, no digit lost.',
  'axis-angle.digitsLost': 'about {lost} of the 16 significant digits lost, {kept} left.',
  'axis-angle.digitsWhy':
    'Why the app computes θ with atan2: near u₁·u₂ = ±1 arccos is steep, so the rounding of u₁·u₂ in its last digit (about 10⁻¹⁶) moves θ by about 10⁻¹⁶ / sin θ; at θ ≈ 10⁻⁶ only about 4 digits are left. atan2 of a sine and a cosine has no steep side. The app takes them as ‖u₂ − u₁‖ and ‖u₂ + u₁‖ of the normalized vectors: θ = 2 atan2(‖u₂ − u₁‖, ‖u₂ + u₁‖), as good as the normalized vectors allow.',
  'axis-angle.twist':
    'ψ = {twist}: R = R(u₂, ψ) R(n, θ), a turn of {turn}, takes u₁ to {carried}, on u₂ = {u2} to {error}; the object’s {axis} axis is now {image}.',
  'axis-angle.twistWhy':
    'Turning about u₂ afterwards leaves u₂ where it is: every ψ gives a rotation taking u₁ to u₂. Its angle φ has cos(φ/2) = cos(ψ/2) cos(θ/2) (n is perpendicular to u₂), so ψ = 0 gives the smallest, θ itself.',
  'axis-angle.twistWhyOpposite':
    'Turning about u₂ afterwards leaves u₂ where it is: every ψ gives a rotation taking u₁ to u₂. Here θ = 180°, so cos(φ/2) = cos(ψ/2) cos(θ/2) = 0: every ψ gives a half turn, about n turned by ψ/2 about u₂. None is smaller than another: ψ only picks the axis.',
  'axis-angle.twistWhyEqual':
    'Turning about u₂ afterwards leaves u₂ where it is: every ψ gives a rotation taking u₁ to u₂. Here u₁ = u₂ and θ = 0: R = R(u₂, ψ), a turn of |ψ| about u₂ itself; ψ = 0, the identity, is the smallest.',
} as const;

const fr: Record<keyof typeof en, string> = {
  'axis-angle.rotation': 'Rotation (n, θ) d’un vecteur v',
  'axis-angle.axis': 'Axe n',
  'axis-angle.v': 'Vecteur v',
  'axis-angle.zeroAxis':
    'Le vecteur nul n’a pas de direction : tapez un axe non nul. Le dernier axe valide est conservé.',
  'axis-angle.zeroV':
    'v = 0 reste nul quelle que soit la rotation : tapez un vecteur non nul. Le dernier v valide est conservé.',
  'axis-angle.zeroU':
    'Le vecteur nul n’a pas de direction : u₁ et u₂ doivent être non nuls. La dernière valeur valide est conservée.',
  'axis-angle.reasonZero': 'il faut un vecteur non nul (le vecteur nul n’a pas de direction)',
  'axis-angle.axisNormalized': 'L’axe {typed} a pour norme {length} : on le normalise, n = {n}.',
  'axis-angle.uNormalized': '{typed} a pour norme {length} : on le normalise en {unit}.',
  'axis-angle.identity': 'θ = {angle} : c’est l’identité. v′ = v, et l’axe ne compte plus : tout n donne R = I.',
  'axis-angle.halfTurn':
    'θ = {angle} : un demi-tour. n et −n donnent la même rotation, R = 2 n nᵀ − I est symétrique, et v′ = 2 v∥ − v : v⊥ change de sens.',
  'axis-angle.view': 'La vue 3D montre',
  'axis-angle.viewParts': 'v décomposé : v∥, v⊥, n×v',
  'axis-angle.viewTerms': 'les trois termes de la formule, mis bout à bout',
  'axis-angle.viewBetween': 'la rotation de u₁ vers u₂',
  'axis-angle.legend': 'Légende de la vue 3D',
  'axis-angle.legendN': 'l’axe, unitaire ; la droite noire passe par l’origine',
  'axis-angle.legendV': 'le vecteur qu’on fait tourner',
  'axis-angle.legendPar': '(v·n) n, la partie selon l’axe : elle ne bouge pas',
  'axis-angle.legendPerp': 'v − v∥, la partie qui tourne',
  'axis-angle.legendCross': 'v⊥ tourné de 90° autour de n (n×v = n×v⊥)',
  'axis-angle.legendPrime': 'v tourné de θ : son extrémité reste sur le cercle en pointillés',
  'axis-angle.legendTerm0': 'premier terme, selon v',
  'axis-angle.legendTerm1': 'deuxième terme, au bout du premier',
  'axis-angle.legendTerm2': 'troisième terme, selon n : les trois aboutissent à v′',
  'axis-angle.legendSum': 'la somme des trois termes',
  'axis-angle.legendU1': 'le vecteur à amener (le point entraîné par l’objet)',
  'axis-angle.legendU2': 'là où u₁ doit arriver',
  'axis-angle.legendMinAxis': 'l’axe de la plus petite rotation',
  'axis-angle.scale': 'Dessiné à l’échelle {scale} pour que v soit visible ; les valeurs sont exactes.',
  'axis-angle.termsScale':
    'La somme est dessinée à l’échelle {scale} et centrée dans la vue, pour bien distinguer les trois termes ; les valeurs sont exactes.',
  'axis-angle.dragHint': 'Faites glisser les extrémités de u₁ et u₂ sur la sphère, ou tapez-les plus bas.',
  'axis-angle.axesCircle': 'axes possibles',
  'axis-angle.describe': 'v = {v} tourné de {angle} autour de n = {n} donne v′ = {prime}',
  'axis-angle.describeBetween':
    'u₁ = {u1} amené sur u₂ = {u2} : {angle} autour de n = {n}, puis ψ = {twist} autour de u₂',
  'axis-angle.formula': 'La formule de Rodrigues, en direct',
  'axis-angle.derivationIntro':
    'La démonstration du cours : on décompose v selon n ; seul v⊥ tourne, dans le plan perpendiculaire à n.',
  'axis-angle.formulaIntro': 'En développant v⊥ = v − (v·n) n, on obtient la formule de Rodrigues :',
  'axis-angle.coefficients':
    'θ = {angle} : cos θ = {cos} ; sin θ = {sin} ; 1 − cos θ = {oneMinusCos}. Avec v·n = {dot}, (1 − cos θ)(v·n) = {k}.',
  'axis-angle.matrix': 'La matrice R(n, θ)',
  'axis-angle.rv': 'R v = {rv} et v′ = {prime} : c’est le même vecteur (écart {diff}).',
  'axis-angle.k2Intro': 'K est le produit vectoriel par n (K v = n × v) ; son carré est la projection n nᵀ moins I :',
  'axis-angle.slip':
    'Petite coquille à repérer : la diapositive « Axe Angle en Matrice » nomme K² la matrice n nᵀ sous son accolade, et celle du résumé écrit R = cos θ I + sin θ K + (1 − cos θ) K². Or K² = n nᵀ − I (ici à {error} près) ; les deux écritures justes sont donc cos θ I + sin θ K + (1 − cos θ) n nᵀ et I + sin θ K + (1 − cos θ) K², qui donnent la même matrice (ici à {diff} près). Le mélange des diapositives vaut R − (1 − cos θ) I, qui n’est une rotation que pour θ = 0 (son déterminant ici : {det}).',
  'axis-angle.equivalences': 'Une rotation, plusieurs (n, θ)',
  'axis-angle.same':
    '(n, θ) = ({n} ; {angle}), (−n, −θ) = ({minusN} ; {minusAngle}) et (n, {plus}) sont la même rotation : leurs matrices diffèrent de {diff1} et {diff2}.',
  'axis-angle.canonical': 'Avec θ entre 0 et {half} : ({n} ; {angle}).',
  'axis-angle.canonicalIdentity': 'θ est un nombre entier de tours : c’est l’identité, quel que soit l’axe.',
  'axis-angle.specialCases':
    'En dehors de ces écritures, deux cas à part : pour θ = 0, tout axe donne l’identité (l’axe ne compte plus) ; pour θ = 180°, n et −n donnent le même demi-tour.',
  'axis-angle.presets': 'Cas particuliers',
  'axis-angle.presetAngle': 'θ = {angle}',
  'axis-angle.useOpposite': 'L’écrire (−n, −θ)',
  'axis-angle.useOtherTurn': 'L’écrire θ = {angle}',
  'axis-angle.between': 'Rotation entre deux vecteurs u₁ → u₂',
  'axis-angle.betweenIntro':
    'L’exemple du cours : la rotation qui amène u₁ sur u₂, autour de n = u₁×u₂/‖u₁×u₂‖, d’angle θ = arccos(u₁·u₂).',
  'axis-angle.twistHint':
    'ψ : une rotation supplémentaire autour de u₂, après celle-ci, que le cours laisse libre. L’objet tourne sur lui-même ; l’image de u₁ reste sur u₂.',
  'axis-angle.presetNearlyOpposite': 'presque opposés',
  'axis-angle.presetNearlyParallel': 'presque parallèles',
  'axis-angle.caseEqual':
    'u₁ et u₂ ont la même direction et le même sens : u₁ × u₂ = 0 (à 10⁻¹² près), le n de la diapositive vaut donc 0/0. Aucune rotation n’est nécessaire (θ = 0) et n’importe quel axe convient : l’application donne l’identité (à 10⁻¹² rad près).',
  'axis-angle.caseOpposite':
    'u₁ et u₂ sont de sens opposés : u₁ × u₂ = 0 là aussi (à 10⁻¹² près), mais θ = 180°, et tout axe perpendiculaire à u₁ donne une plus petite rotation : c’est le cercle en pointillés des axes possibles. L’application choisit n = {n}.',
  'axis-angle.caseNearlyOpposite':
    'Presque opposés (θ = {angle}) : n = u₁×u₂/‖u₁×u₂‖ dépend de la minuscule part de u₂ qui s’écarte de −u₁. Déplacez u₂ d’un rien et n peut passer n’importe où sur le cercle en pointillés des axes perpendiculaires à u₁.',
  'axis-angle.caseNearlyParallel': 'Presque parallèles (θ = {angle}) : voyez plus bas combien de chiffres arccos perd.',
  'axis-angle.digits':
    'θ en radians : arccos(u₁·u₂) = {acos} ; atan2(‖u₁×u₂‖, u₁·u₂) = {atan2} (sur u₁ et u₂ tels quels, sans les normaliser : la référence) ; l’application : {app}. arccos s’écarte de la référence de {relative} (en relatif) : {verdict}',
  'axis-angle.digitsNone': 'pas plus que l’arrondi, aucun chiffre perdu.',
  'axis-angle.digitsLost': 'environ {lost} chiffres significatifs perdus sur 16, il en reste {kept}.',
  'axis-angle.digitsWhy':
    'Pourquoi l’application calcule θ avec atan2 : près de u₁·u₂ = ±1, la pente d’arccos est très forte ; l’arrondi de u₁·u₂ sur son dernier chiffre (environ 10⁻¹⁶) déplace θ d’environ 10⁻¹⁶ / sin θ, et pour θ ≈ 10⁻⁶ il ne reste qu’environ 4 chiffres justes. atan2 d’un sinus et d’un cosinus n’a pas ce défaut. L’application les prend comme ‖u₂ − u₁‖ et ‖u₂ + u₁‖ des vecteurs normalisés : θ = 2 atan2(‖u₂ − u₁‖, ‖u₂ + u₁‖), aussi juste que le permettent les vecteurs normalisés.',
  'axis-angle.twist':
    'ψ = {twist} : R = R(u₂, ψ) R(n, θ), une rotation de {turn}, envoie u₁ sur {carried}, c’est-à-dire sur u₂ = {u2} à {error} près ; l’axe {axis} de l’objet est maintenant {image}.',
  'axis-angle.twistWhy':
    'Tourner ensuite autour de u₂ laisse u₂ en place : tout ψ donne une rotation qui amène u₁ sur u₂. Son angle φ vérifie cos(φ/2) = cos(ψ/2) cos(θ/2) (n est perpendiculaire à u₂) : ψ = 0 donne la plus petite, d’angle θ.',
  'axis-angle.twistWhyOpposite':
    'Tourner ensuite autour de u₂ laisse u₂ en place : tout ψ donne une rotation qui amène u₁ sur u₂. Ici θ = 180°, donc cos(φ/2) = cos(ψ/2) cos(θ/2) = 0 : tout ψ donne un demi-tour, autour de n tourné de ψ/2 autour de u₂. Aucun n’est plus petit qu’un autre : ψ ne fait que choisir l’axe.',
  'axis-angle.twistWhyEqual':
    'Tourner ensuite autour de u₂ laisse u₂ en place : tout ψ donne une rotation qui amène u₁ sur u₂. Ici u₁ = u₂ et θ = 0 : R = R(u₂, ψ), une rotation de |ψ| autour de u₂ lui-même ; ψ = 0, l’identité, est la plus petite.',
};

export const messages: PageCatalog = { en, fr };

// its keys join the site's MessageKey (src/i18n): every t(key) is type-checked
declare module '../../i18n' {
  interface PageMessages extends Record<keyof typeof en, string> {}
}
