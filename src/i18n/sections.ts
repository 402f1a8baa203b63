/** The lecture's own section titles, as its slides name them: French in both languages, so a student finds the slide. */
export const LECTURE_SECTIONS = {
  'planned.section.axisAngle': 'Focus axe-angle, Rodrigues',
  'planned.section.quaternions': 'Focus sur quaternions',
  'planned.section.interpolation': 'Interpolation de quaternions',
  'planned.section.affine': 'Transformations affines : décomposition polaire',
  'planned.section.transforms': 'Précautions avec l’ordre des transformations',
  'planned.section.camera': 'View matrix',
  'planned.section.arcball': 'ArcBall / Trackball',
  'planned.section.normals': 'Normal transform',
  'planned.section.exercises': 'Exercices',
} as const;
