/**
 * The strings every page shares, in English (each page's own are in its messages.ts). fr.ts has the same keys (checked
 * by the type and a test).
 */
import { LECTURE_SECTIONS_EN } from './sections';

export const en = {
  'site.title': 'Rotations in 3D — an interactive companion',
  'site.tagline': 'See what the lecture says: every picture tied to live numbers and the lecture’s formulas.',
  'site.gallery': 'All pages',
  'site.language': 'Language',
  'site.footerDegrees':
    'Companion to the lecture “Rotations” (3D computer graphics). The math runs in radians; angles here are in degrees, as in the lecture.',
  'site.footer':
    'Companion to the lecture “Rotations” (3D computer graphics). The math runs in radians; angles are shown in degrees or radians (the switch at the top of each page).',
  'site.conventions': 'Conventions',
  'site.angleUnit': 'Angles in',
  'site.degrees': '° — angles in degrees', // the visible text first (WCAG 2.5.3): “click rad” works
  'site.radians': 'rad — angles in radians',
  // the header's display switch (issue 23, item 4: display=projector)
  'site.display': 'Display',
  'site.displayNormal': 'Screen',
  'site.displayProjector': 'Projector',
  'site.skip': 'Skip to the demo',
  'site.lectureOrder': 'In the lecture’s order',
  'part.rotations': 'Representing rotations',
  'part.interpolation': 'Interpolating rotations and transforms',
  'part.transforms': 'Transforms, the camera, the ArcBall and normals',
  'part.exercises': 'Exercises',
  'gallery.lecture': 'Lecture: {section}',
  'gallery.forLecturers': 'For lecturers',
  'gallery.lecturerTitle': 'The lecture, slide by slide',
  'gallery.lecturerGoal':
    'Every slide with the page and state that shows it: open it, embed it in your slides, or download its figure; an embed builder and the postMessage API.',
  'gallery.apiTitle': 'The math module: API reference',
  'gallery.apiGoal':
    'Every function of src/math and its interop with three.js and gl-matrix, with its formula and conventions; usable from your own page or Node (npm run build:lib).',
  // the gallery's pictures (issue 27): what each shows, by page (src/gallery-pictures.ts)
  'gallery.alt.representations':
    'A box turned by one rotation (XYZ Euler angles 30°, 20°, 45°), its turned axes x′, y′, z′ over the world’s x, y, z.',
  'gallery.alt.euler':
    'Three nested gimbal rings, orange, blue and green, turning a box by the XYZ Euler angles 30°, 60°, 20°.',
  'gallery.alt.axisAngle':
    'Rodrigues’ formula in arrows: the axis n, a vector v split along and across n, and v turned by 80° about n into v′ on its circle.',
  'gallery.alt.quaternions':
    'Two copies of a box, turned by q₁q₂ and by q₂q₁: the same two quarter turns in the two orders give two orientations.',
  'gallery.alt.interpolation':
    'Four spheres side by side, matrix lerp, Euler lerp, LERP and SLERP, each with a box halfway between the same two orientations and its path traced.',
  'gallery.alt.affine':
    'Four blocks halfway between two 4×4 keys: the naive lerp nearly flat (det near 0), the lecture’s 7 steps, rigid only, and the screw about its axis.',
  'gallery.alt.transforms':
    'One teapot under M₁ = TR and under M₂ = RT: turned where it stands then moved, or moved then swung about the origin along an arc.',
  'gallery.alt.camera':
    'The world from outside: a camera with its right, up and back axes looking at a small house, and an inset of what the camera sees.',
  'gallery.alt.arcball':
    'The ArcBall: a sphere over the screen’s disc, the points p₁ and p₂ on it and the arc between them, and the screen seen along −z in an inset.',
  'gallery.alt.normals':
    'One ellipsoid drawn twice with its normal arrows: its normals transformed by M (wrong) and by (M⁻¹)ᵀ (right).',
  'gallery.alt.exercises':
    'The list of exercises in the lecture’s order, grouped by part, each with the kind of answer it takes, and the count solved.',
  'gallery.alt.lecturer':
    'The lecture’s slides in order, each with its title, the page and state that show it, and a small live preview of the 3D view.',
  'embed.copy': 'Copy embed code',
  'embed.compact': 'Compact (the main part only, to fit a 16:9 slide)',
  'embed.copied': 'Embed code copied to the clipboard.',
  'embed.copyFailed': 'Copy it from here:',
  'figure.open': 'Download figure',
  'figure.png': 'The 3D view as a picture (PNG), for a slide',
  'figure.size': 'Size',
  'figure.square': 'square',
  'figure.background': 'Background',
  'figure.transparent': 'Transparent',
  'figure.white': 'White',
  // issue 23, item 10: the figure for a dark slide
  'figure.dark': 'Transparent, for a dark slide (light lines and labels)',
  'figure.readout': 'With the main formula beside the view',
  'figure.downloadPng': 'Download PNG',
  'figure.formulas': 'The formulas shown on the page',
  'figure.formula': 'Formula',
  'figure.downloadSvg': 'Download SVG',
  'figure.downloadTex': 'Download TeX of all (for Beamer)',
  'figure.noFormulas': 'No formula is shown on the page now.',
  'figure.rendering': 'Rendering…',
  'figure.typesetting': 'Typesetting…',
  'figure.done': 'Downloaded {file}',
  'figure.noWebgl':
    'No picture: this browser cannot draw the 3D view (WebGL is not available). The formulas can still be downloaded.',
  'figure.failed': 'The figure could not be made (the 3D view may have been interrupted): try again.',
  'figure.needsNetwork':
    'A formula as SVG, or in the PNG, needs the network: its typesetter (MathJax, 1.6 MB) is not kept offline. The PNG (without “With the main formula beside the view”) and the TeX work offline.',
  'figure.svgFailed': 'This formula could not be typeset as SVG ({error}); its TeX can still be downloaded.',
  'notice.ignored': 'Ignored URL parameter “{name}”: {reason}',
  'reason.number': 'expected a number between {min} and {max}',
  'reason.numbers': 'expected {count} numbers between {min} and {max}',
  'reason.oneOf': 'expected one of {allowed}',
  'reason.unknown': 'not a parameter of this page',
  'reason.repeated': 'given {count} times: the first one is used',
  'reason.messageValue':
    'expected a string, a finite number, a boolean or an array of finite numbers (nested arrays are read row by row)',
  'reason.messageState': 'expected an object of URL parameters',
  'reason.siteOnly': 'set by the page URL only',
  // ?focus= (issue 23, the slide map): the ids a lecturer can pick from
  'reason.noCard': 'no card of this page is called “{id}”; its cards: {ids}',
  'notice.dismiss': 'Dismiss',
  // issue 27, the site offline (src/ui/offline.ts)
  'update.ready': 'New version of the site — reload to use it.',
  'update.reload': 'Reload',
  'notice.degreesInUrl':
    'Angles in a URL are in degrees, whatever the unit shown: {name}={value} is {typed}°, that is {rad} rad.',
  'notice.meantRadians': 'Did you mean {typed} rad = {deg}°?',
  'viewport.noWebgl':
    'This browser cannot show the 3D view (WebGL is not available). The numbers and formulas below still work.',
  'viewport.contextLost': 'The 3D view was interrupted by the graphics driver; it restarts by itself.',
  'viewport.reset': 'Reset view',
  'viewport.label':
    '3D view: {description}. Drag to look around, or focus it and use the arrow keys to turn it, + and − to zoom, Home to reset.',
  'input.invalidNumber': 'Not a number: “{text}”. Type digits, e.g. 12.5.',
  'input.invalidRadians': 'Not an angle in radians: “{text}”. Type e.g. 1.5708, pi/2 or -π/4.',
  'input.mixedSeparators':
    '“{text}”: one number or two? The numbers are separated by commas and by spaces, and in English the decimal mark is a point (10.5). Separate them all the same way.',
  'input.thousands': '“{text}”: a thousands separator or a decimal comma? Write 1000 or 1.000.',
  'input.notFinite': 'Too large to compute with: “{text}”.',
  'input.emptyEntry': 'A number is missing between {before} and {after} in “{text}”: type it, or remove a separator.',
  'input.empty': 'Empty: type {expected} numbers.',
  'input.emptyOne': 'Empty: type a number.',
  'input.wrongCount': 'Expected {expected} numbers, got {count}: read as {read}.',
  'input.wrongCountComma':
    'Expected {expected} numbers, got {count}: read as {read}. In English the decimal mark is a point: write 0.3, not 0,3.',
  'input.wrongCountOne': 'Expected one number, got {count}: read as {read}.',
  'input.wrongCountOneComma':
    'Expected one number, got {count}: read as {read}. In English the decimal mark is a point: write 0.3, not 0,3.',
  'input.wrongCountMatrix3':
    'Expected 3 numbers for a row, or 9 or 16 for a whole matrix; got {count}: read as {read}.',
  'input.wrongCountMatrix4':
    'Expected 4 numbers for a row, or a whole matrix: 16 numbers, or 9 (a 3×3: the linear part) or 12 (a 3×4: [R | t]); got {count}: read as {read}.',
  'input.outOfRange': 'Out of range: {value}. Expected between {min} and {max}.',
  'input.pasteRefused': 'Not pasted (the field keeps its text): “{text}”. {reason}',
  'input.radiansInDegrees': 'This field takes degrees: {text} rad is {deg}°.',
  'input.degreesInRadians': 'This field takes radians: {text}° is {rad} rad.',
  'input.sameAngle': '{typed} is the same angle as {shown}.',
  'input.sameRotation':
    '{typed} is outside {min} to {max}: the same rotation is shown, with {shown} here and the other values adjusted.',
  'input.meantDegrees': 'Did you mean {deg}° ({rad} rad)?',
  'input.useDegrees': 'Use {deg}°',
  'input.meantRadians': 'Did you mean {pi} rad = {deg}°?',
  'input.useRadians': 'Use {pi} rad',
  'input.numbersHint': 'Separate numbers with commas, spaces or semicolons; decimal point: {example}',
  'input.radiansHint':
    'In radians, separated by commas, spaces or semicolons; decimal point; π as pi: 1.5708, pi/4, -π/2',
  'input.row': 'Row {n}',
  'input.matrixHint':
    'Row by row, as in the lecture: {example}. A whole matrix can be pasted into any row, from MATLAB, numpy, Mathematica, a spreadsheet, three.js or gl-matrix.',
  'input.readLecture': 'Read {count} numbers row by row, as the lecture writes them.',
  'input.readNested': 'Read {count} numbers row by row, as the text gives its rows.',
  'input.readNamedRows': 'Read {count} numbers row by row, as {name} takes them.',
  'input.readNamedColumns': 'Read {count} numbers column by column, as {name} stores them.',
  'input.readChosenRows': 'Read {count} numbers row by row, as you asked.',
  'input.readChosenColumns': 'Read {count} numbers column by column, as you asked.',
  'input.readBlock': 'A 4×4 matrix: its upper-left 3×3 block is used.',
  'input.readLinear':
    'A 3×3 matrix: taken as the linear part, with no translation (the last row and column are the identity’s).',
  'input.readAffine': 'A 3×4 matrix [R | t]: its last row is 0, 0, 0, 1.',
  'input.readAsColumns': 'Read them as columns',
  'input.readAsRows': 'Read them as rows',
  'input.value': 'value',
  'input.apply': 'Apply',
  'formula.scroll': 'Scroll sideways to see the whole formula →',
  'readout.lecture': 'Lecture (rows)',
  'readout.lectureWhy': 'Row-major: each line is one row, as printed on the slides.',
  'readout.threeSet': 'three.js Matrix{n}.set(…)',
  'readout.threeSetWhy': 'Row-major: set() takes its {count} arguments row by row, like the slides.',
  'readout.threeElements': 'three.js .elements',
  'readout.threeElementsWhy':
    'Column-major: .elements stores the matrix column after column, so it reads as the transpose.',
  'readout.gl': 'gl-matrix array',
  'readout.glWhy': 'Column-major: gl-matrix (mat{n}.fromValues) stores matrices as WebGL expects them.',
  'readout.glsl': 'GLSL constructor',
  'readout.glslWhy': 'Column-major: mat{n}(…) takes its arguments column by column.',
  'readout.layout': 'Matrix layout',
  'readout.copy': 'Copy',
  'readout.copied': 'Copied.',
  'readout.copyWhat': 'Copy {what}',
  'readout.copyFailed': 'Not copied: select the code and copy it.',
  'representations.title': 'Same rotation, every notation',
  'representations.goal':
    'Type or drag any representation — matrix, Euler angles (24 conventions), axis-angle, rotation vector, quaternion — and watch all the others follow.',
  'shared.eulerAngles': 'Euler angles',
  'shared.convention': 'Convention',
  'shared.t': 't',
  'shared.plotAgainst': '{y} against {x}',
  'shared.stop': 'Stop',
  'euler.title': 'Euler angles & gimbal lock',
  'euler.goal':
    'Three nested rings turn the object; at the singular middle angle two rings line up and a degree of freedom is lost.',
  'quaternions.title': 'Quaternions: the algebra, and how they rotate',
  'quaternions.goal':
    'Multiply 1, i, j, k and two quaternions, turn a vector with q v q*, and see why q and −q are one rotation, what a non-unit q does, and how q comes back from its matrix.',
  'axis-angle.title': 'Axis-angle & Rodrigues',
  'axis-angle.goal':
    'Turn a vector v by θ about an axis n and watch Rodrigues’ formula at work: v∥, v⊥, n×v, its three terms and its matrix; then the rotation that takes one vector onto another, and its free twist.',
  'interpolation.title': 'LERP vs SLERP',
  'interpolation.goal':
    'Matrix, Euler, LERP and SLERP side by side; paths on the sphere, angular speed, shortest path.',
  'affine.title': 'Affine interpolation & polar decomposition',
  'affine.goal': 'M = R D by SVD and by the iteration R ← ½(R + R⁻ᵀ); the lecture’s seven steps.',
  'transforms.title': 'Order of transformations',
  'transforms.goal':
    'TR vs RT, rotating about a point or a mesh’s barycenter, the inverse of [sR t; 0 1], and one matrix handed to three.js, gl-matrix and GLSL.',
  'camera.title': 'The view matrix',
  'camera.goal': 'Cam = [right up back eye], View = Cam⁻¹; the spherical camera and its missing degree of freedom.',
  'arcball.title': 'ArcBall',
  'arcball.goal': 'The sphere/hyperbola projection, rotations between projected points, the twist drift.',
  'normals.title': 'Transforming normals',
  'normals.goal': 'Normals by M (wrong) vs (M⁻¹)ᵀ (right) under non-uniform scale and shear.',
  // the exercises' progress, shown by the gallery too
  'exercises.progressAll': '{solved} of {total} solved',
  'exercises.reset': 'Reset progress',
  'exercises.resetConfirm': 'Really reset? Press again',
  'exercises.resetDone': 'Progress reset.',
  'exercises.title': 'Exercises',
  'exercises.goal': 'The lecture’s exercises and generated ones, checked up to equivalence, with hints.',
  // partial credit (issue 27): the score over every exercise, shown by the gallery too
  'exercises.scoreAll': 'Score over every exercise (the best of each): {percent}.',
  ...LECTURE_SECTIONS_EN,
} as const;

/** The keys of the strings every page shares (a page's own are in its messages.ts). */
export type CommonKey = keyof typeof en;
export type Messages = Record<CommonKey, string>;
