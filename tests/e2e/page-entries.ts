/** The built pages, as the generic e2e checks (pages.spec.ts, nowebgl.spec.ts) know them: one entry per page. */

/** What the generic checks need to know of a page: one entry per page joins it to all of them. */
export interface PageEntry {
  readonly path: string;
  readonly title: { readonly en: string; readonly fr: string };
  /** A state with the page's fullest readouts (a lock, a singular case): the fit and compact checks use it. */
  readonly richState: string;
  /**
   * An angle slider (step 0.1°, Page Up +10°) by its accessible name, the text field beside it, and the
   * one URL parameter it writes: `state(deg)` sets it alone (`name=value`), `url(deg)` matches it in the URL.
   */
  readonly slider: { readonly name: string; readonly field: string; state(deg: number): string; url(deg: number): RegExp };
  /** The page's own parameter (the slider's) given a malformed value, and the start of the French notice about it. */
  readonly malformed: { readonly value: string; readonly fr: string };
  /** States besides the default where every region must still have its own name. */
  readonly regionStates: readonly string[];
}

const escaped = (deg: number) => String(deg).replace(/[.]/g, '\\.');
const eulerSlider = {
  name: 'α', field: 'α (°)',
  state: (deg: number) => `euler=${deg},20,30`,
  url: (deg: number) => new RegExp(`euler=${escaped(deg)},`),
};
const eulerMalformed = { value: '1,2', fr: 'Paramètre d’URL « euler » ignoré : il faut 3 nombres entre −10000 et 10000' };

export const PAGES: readonly PageEntry[] = [
  {
    path: 'representations/', title: { en: 'Same rotation, every notation', fr: 'Une rotation, toutes les notations' },
    richState: 'conv=ZXZ&euler=-123.45,0,-67.89', slider: eulerSlider, malformed: eulerMalformed, regionStates: ['passive=1'],
  },
  {
    path: 'euler/', title: { en: 'Euler angles & gimbal lock', fr: 'Angles d’Euler et blocage de cardan' },
    richState: 'conv=XYZ&euler=-123.45,-90,-67.89', slider: eulerSlider, malformed: eulerMalformed, regionStates: ['euler=0,90,0'],
  },
  {
    path: 'quaternions/', title: { en: 'Quaternions: the algebra, and how they rotate', fr: 'Quaternions : l’algèbre et les rotations' },
    richState: 'q1=0,0,2,0.000002&v=0.3,-1,0.8', regionStates: ['q1=0,0,2,0'],
    // θ₁ turns q1 about its axis, z here: q1 = (0, 0, sin(θ/2), cos(θ/2)), written with the URL's 10 significant digits
    slider: (() => {
      const short = (x: number) => String(Number(x.toPrecision(10)) + 0).replace('e+', 'e');
      const aboutZ = (deg: number) => `0,0,${short(Math.sin((deg * (Math.PI / 180)) / 2))},${short(Math.cos((deg * (Math.PI / 180)) / 2))}`;
      return { name: 'θ₁', field: 'θ₁ (°)', state: (deg: number) => `q1=${aboutZ(deg)}`, url: (deg: number) => new RegExp(`q1=${aboutZ(deg).replace(/[.]/g, '\\.')}(&|$)`) };
    })(),
    malformed: { value: '1,2', fr: 'Paramètre d’URL « q1 » ignoré : il faut 4 nombres entre −1000000 et 1000000' },
  },
  {
    path: 'axis-angle/', title: { en: 'Axis-angle & Rodrigues', fr: 'Axe-angle et Rodrigues' },
    richState: 'axis=1,0,1&angle=180&u1=1,0,0&u2=-1,0,0', regionStates: ['view=between&u1=1,0,0&u2=-1,0,0', 'angle=0&view=terms'],
    slider: { name: 'θ', field: 'θ (°)', state: (deg: number) => `angle=${deg}`, url: (deg: number) => new RegExp(`angle=${escaped(deg)}(&|$)`) },
    malformed: { value: '1,2', fr: 'Paramètre d’URL « angle » ignoré : il faut un nombre entre −10000 et 10000' },
  },
  // one entry per new page, here
];
