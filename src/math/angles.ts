/**
 * Angles: the math module takes and returns radians everywhere; degrees are the pages' and URLs' unit.
 * @module
 */

/** Radians per degree: `angleDeg * DEG` is in radians, `angleRad / DEG` in degrees. */
export const DEG = Math.PI / 180;
