// Only gl-matrix's common module is loaded here, so the type is set before the others exist.
import { setMatrixArrayType } from 'gl-matrix/esm/common.js';
setMatrixArrayType(Array);
