/**
 * Lengths this small (subnormal components) keep only a few significant bits: normalizing divides by
 * a rounded length. Scaling by a power of two first is exact and brings back full precision.
 */
export const TINY_LENGTH = 2 ** -500;
export const UPSCALE = 2 ** 600;
