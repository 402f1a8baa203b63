/** The lecturer page's own strings, bundled with this page only (the site's shared ones are in src/i18n). */
import type { PageCatalog } from '../../i18n';

const en = {
  'lecturer.title': 'For lecturers: the slide map, embeds, postMessage',
  'lecturer.goal':
    'Every slide of the lecture with the page and state that show it; embed code for your slides, and a slide that drives the page.',
  'lecturer.section': 'the whole lecture, slide by slide',
  'lecturer.contents': 'On this page',
  'lecturer.apiReference': 'The math module as a library: the API reference',
  'lecturer.apiReferenceOffline':
    'The math module’s API reference is not in these offline files: it comes with the hosted site (its api/ folder, made by npm run build).',
  'lecturer.mapHeading': 'The lecture, slide by slide',
  'lecturer.mapIntro':
    'Each slide by its own title, in the lecture’s order, with the page and the state that show what it says. Open it, or copy its link or its embed code (compact, 16:9, for a slide); the small preview loads when the row comes into view.',
  'lecturer.slideLabel': 'Slide {n}',
  'lecturer.nothing': 'Nothing to show',
  'lecturer.open': 'Open {page}',
  'lecturer.openLabel': 'Open {page}: slide {n}', // the visible text first (WCAG 2.5.3)
  'lecturer.params': 'State: {params}',
  'lecturer.focus': 'Opens on the card focus={id}: scrolled to and outlined, and kept in the compact embed.',
  'lecturer.link': 'Link',
  'lecturer.linkOf': 'the link of slide {n}',
  'lecturer.embed': 'Embed code',
  'lecturer.embedOf': 'the embed code of slide {n}',
  'lecturer.preview': 'Preview of slide {n}: {page}',
  'lecturer.apiHeading': 'A slide that drives the page: postMessage',
  'lecturer.apiIntro':
    'An embedded page listens to its parent window and answers it. Every message is a plain object with a type; the state holds the page’s URL parameters (angles in degrees), as strings, numbers, booleans or arrays of numbers.',
  'lecturer.apiSetState':
    'to the page: set the parameters named in state, as the page’s own controls would — so a parameter not named may follow (a new conv keeps the orientation and re-derives the angles; on the interpolation page, both keys).',
  'lecturer.apiState': 'from the page, after each change: page (its id) and state (all its parameters, as strings).',
  'lecturer.apiResize':
    'from the page, whenever its content’s height changes: page and height in px (a host may size the iframe from it). Never 0: a hidden frame (a slide out of sight) says nothing.',
  'lecturer.apiKey':
    'from the page, in a deck: page and key, a key the page does not use (PageDown, PageUp, the arrows, Space, N, P), for the host to move its slides. For reveal.js the page also posts its own message, the string \'{"method":"next"}\' or \'{"method":"prev"}\'.',
  'lecturer.apiError':
    'from the page, when something sent cannot be used: page and ignored, a list of { name, reason } (reasons in English). What could not be used keeps its value.',
  'lecturer.apiDeck':
    'In a deck (reveal.js or another): PageDown and PageUp, what a presenter’s remote sends, always go to the deck, even after a click into the embed; the arrows, Space, N and P too, unless the control that has the focus uses them (a slider, a list, a text field, the 3D view). The 3D view keeps the arrows while it has the focus: Escape gives them back to the deck. reveal.js needs nothing more than the iframe code (its postMessage option, on by default); another host listens to rotations:key. An embed keeps its state when the deck leaves its slide and comes back, written with src as the builder writes it (reveal.js unloads an iframe written with data-src).',
  'lecturer.apiSample': 'A host page, as a lecturer writes it',
  'lecturer.demoHeading': 'Try it: the Euler page, embedded',
  'lecturer.demoFrame': 'The Euler page, embedded (compact), driven by the buttons',
  'lecturer.sendGood': 'Send a whole state',
  'lecturer.sendPartial': 'Send conv alone',
  'lecturer.sendBad': 'Send a bad value',
  'lecturer.sent': 'Sent: {message}',
  'lecturer.log': 'Messages received, newest first',
  'lecturer.logEmpty': 'None yet.',
  'lecturer.clear': 'Clear the log',
  'lecturer.builderHeading': 'Embed builder',
  'lecturer.builderIntro':
    'Pick a page and set its state in the live preview below (it is the page itself): the code follows what the preview reports.',
  'lecturer.pickPage': 'Page',
  'lecturer.embedLang': 'Language of the embed',
  'lecturer.layout': 'Layout',
  'lecturer.compact': 'Compact: the 3D view and the main controls, for a 16:9 slide',
  'lecturer.full': 'Full: the whole demo',
  'lecturer.projector': 'Projector: larger type, heavier lines and labels (display=projector)',
  'lecturer.size': 'Size',
  'lecturer.width': 'Width (px)',
  'lecturer.height': 'Height (px)',
  'lecturer.preset': '{w} × {h}',
  'lecturer.sizeInvalid': 'Expected a whole number of pixels from {min} to {max}: the last valid size is kept.',
  'lecturer.code': 'The <iframe> code',
  'lecturer.previewOf': 'Live preview of the embed: {page}',
  'lecturer.scale': 'The preview is shown at {percent} % of the embed’s size.',
  'lecturer.builderLog': 'Messages from the preview, newest first',
} as const;

const fr: Record<keyof typeof en, string> = {
  'lecturer.title': 'Pour l’enseignant : le plan des diapositives, l’intégration, postMessage',
  'lecturer.goal':
    'Chaque diapositive du cours avec la page et l’état qui la montrent ; le code d’intégration pour vos diapositives, et une diapositive qui pilote la page.',
  'lecturer.section': 'tout le cours, diapositive par diapositive',
  'lecturer.contents': 'Sur cette page',
  'lecturer.apiReference': 'Le module de mathématiques comme bibliothèque : la référence de l’API',
  'lecturer.apiReferenceOffline':
    'La référence de l’API du module de mathématiques n’est pas dans ces fichiers hors ligne : elle accompagne le site en ligne (son dossier api/, produit par npm run build).',
  'lecturer.mapHeading': 'Le cours, diapositive par diapositive',
  'lecturer.mapIntro':
    'Chaque diapositive sous son propre titre, dans l’ordre du cours, avec la page et l’état qui montrent ce qu’elle dit. Ouvrez-la, ou copiez son lien ou son code d’intégration (compact, 16:9, pour une diapositive) ; le petit aperçu se charge quand la ligne apparaît à l’écran.',
  'lecturer.slideLabel': 'Diapositive {n}',
  'lecturer.nothing': 'Rien à montrer',
  'lecturer.open': 'Ouvrir {page}',
  'lecturer.openLabel': 'Ouvrir {page} : diapositive {n}',
  'lecturer.params': 'État : {params}',
  'lecturer.focus':
    'S’ouvre sur la carte focus={id} : la page défile jusqu’à elle et l’encadre, et l’intégration compacte la garde.',
  'lecturer.link': 'Lien',
  'lecturer.linkOf': 'le lien de la diapositive {n}',
  'lecturer.embed': 'Code d’intégration',
  'lecturer.embedOf': 'le code d’intégration de la diapositive {n}',
  'lecturer.preview': 'Aperçu de la diapositive {n} : {page}',
  'lecturer.apiHeading': 'Une diapositive qui pilote la page : postMessage',
  'lecturer.apiIntro':
    'Une page intégrée écoute la fenêtre qui la contient et lui répond. Chaque message est un objet simple avec un type ; state contient les paramètres d’URL de la page (angles en degrés), en chaînes, nombres, booléens ou tableaux de nombres.',
  'lecturer.apiSetState':
    'vers la page : fixe les paramètres nommés dans state, comme le feraient les commandes de la page — un paramètre non nommé peut donc suivre (une nouvelle conv garde l’orientation et recalcule les angles ; sur la page d’interpolation, les deux clés).',
  'lecturer.apiState':
    'de la page, après chaque changement : page (son identifiant) et state (tous ses paramètres, en chaînes).',
  'lecturer.apiResize':
    'de la page, chaque fois que la hauteur de son contenu change : page et height en px (l’hôte peut en tirer la hauteur de l’iframe). Jamais 0 : un cadre caché (une diapositive hors de vue) ne dit rien.',
  'lecturer.apiKey':
    'de la page, dans une présentation : page et key, une touche dont la page ne se sert pas (Page suivante, Page précédente, les flèches, Espace, N, P), pour que l’hôte change de diapositive. Pour reveal.js, la page envoie aussi son propre message, la chaîne \'{"method":"next"}\' ou \'{"method":"prev"}\'.',
  'lecturer.apiError':
    'de la page, quand une valeur envoyée est inutilisable : page et ignored, une liste de { name, reason } (raisons en anglais). Ce qui n’a pas pu servir garde sa valeur.',
  'lecturer.apiDeck':
    'Dans une présentation (reveal.js ou une autre) : Page suivante et Page précédente, ce qu’envoie la télécommande du présentateur, vont toujours à la présentation, même après un clic dans l’intégration ; les flèches, Espace, N et P aussi, sauf si la commande qui a le focus s’en sert (un curseur, une liste, un champ de texte, la vue 3D). La vue 3D garde les flèches tant qu’elle a le focus : Échap les rend à la présentation. reveal.js n’a besoin de rien de plus que le code de l’iframe (son option postMessage, active par défaut) ; un autre hôte écoute rotations:key. Une intégration garde son état quand la présentation quitte sa diapositive et y revient, écrite avec src comme l’écrit le générateur (reveal.js décharge une iframe écrite avec data-src).',
  'lecturer.apiSample': 'Une page hôte, telle qu’un enseignant l’écrit',
  'lecturer.demoHeading': 'Essayez : la page des angles d’Euler, intégrée',
  'lecturer.demoFrame': 'La page des angles d’Euler, intégrée (compacte), pilotée par les boutons',
  'lecturer.sendGood': 'Envoyer un état complet',
  'lecturer.sendPartial': 'Envoyer conv seul',
  'lecturer.sendBad': 'Envoyer une valeur fausse',
  'lecturer.sent': 'Envoyé : {message}',
  'lecturer.log': 'Messages reçus, du plus récent au plus ancien',
  'lecturer.logEmpty': 'Aucun pour l’instant.',
  'lecturer.clear': 'Vider le journal',
  'lecturer.builderHeading': 'Générateur d’intégration',
  'lecturer.builderIntro':
    'Choisissez une page et réglez son état dans l’aperçu ci-dessous (c’est la page elle-même) : le code suit ce que l’aperçu annonce.',
  'lecturer.pickPage': 'Page',
  'lecturer.embedLang': 'Langue de la page intégrée',
  'lecturer.layout': 'Disposition',
  'lecturer.compact': 'Compacte : la vue 3D et les commandes principales, pour une diapositive 16:9',
  'lecturer.full': 'Complète : toute la démonstration',
  'lecturer.projector': 'Projecteur : texte plus grand, traits et étiquettes plus épais (display=projector)',
  'lecturer.size': 'Taille',
  'lecturer.width': 'Largeur (px)',
  'lecturer.height': 'Hauteur (px)',
  'lecturer.preset': '{w} × {h}',
  'lecturer.sizeInvalid':
    'Il faut un nombre entier de pixels de {min} à {max} : la dernière taille valide est conservée.',
  'lecturer.code': 'Le code <iframe>',
  'lecturer.previewOf': 'Aperçu en direct de la page intégrée : {page}',
  'lecturer.scale': 'L’aperçu est affiché à {percent} % de la taille de l’intégration.',
  'lecturer.builderLog': 'Messages de l’aperçu, du plus récent au plus ancien',
};

export const messages: PageCatalog = { en, fr };

// its keys join the site's MessageKey (src/i18n): every t(key) is type-checked
declare module '../../i18n' {
  interface PageMessages extends Record<keyof typeof en, string> {}
}
