/**
 * gl-matrix in float64, as an oracle: the array type must be set before gl-matrix's modules
 * create their internal temporaries, so gl64-setup (which loads only gl-matrix's common module)
 * comes first, and both import the same ES module files.
 */
import './gl64-setup';
export * from 'gl-matrix/esm/index.js';
