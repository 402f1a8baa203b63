/**
 * The lecture's own section titles, as its slides name them, so a student finds the slide: in French
 * in both languages, with the English beside it on the English pages. One per lecture page's `section`
 * key (its meta.ts): tests/unit/registry.test.ts checks them against the page registry (i18n imports no page).
 */
const SECTIONS = {
  'representations.section': [
    'Rotations 3D : 3 degrés de liberté, représentation non unique',
    '3D rotations: 3 degrees of freedom, no unique representation',
  ],
  'euler.section': ['Focus angles d’Euler ; limitations des angles d’Euler', 'Euler angles and their limitations'],
  'axis-angle.section': ['Focus axe-angle, Rodrigues', 'Axis-angle, Rodrigues’ formula'],
  'quaternions.section': ['Focus sur quaternions', 'Quaternions'],
  'interpolation.section': ['Interpolation de quaternions', 'Interpolating quaternions'],
  'affine.section': ['Transformations affines : décomposition polaire', 'Affine transformations: polar decomposition'],
  'transforms.section': ['Précautions avec l’ordre des transformations', 'Mind the order of transformations'],
  'camera.section': ['View matrix', 'The view matrix'],
  'arcball.section': ['ArcBall / Trackball', 'ArcBall / trackball'],
  'normals.section': ['Normal transform', 'Transforming normals'],
  'exercises.section': ['Exercices', 'Exercises'],
} as const;

type SectionKey = keyof typeof SECTIONS;
const each = (f: (fr: string, en: string) => string) =>
  Object.fromEntries(Object.entries(SECTIONS).map(([key, [fr, en]]) => [key, f(fr, en)])) as Record<SectionKey, string>;

export const LECTURE_SECTIONS_FR = each((fr) => `« ${fr} »`);
export const LECTURE_SECTIONS_EN = each((fr, en) => `“${fr}” (${en})`);
