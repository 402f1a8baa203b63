// gl-matrix's ES module files, typed as the package's main entry.
declare module 'gl-matrix/esm/common.js' {
  export function setMatrixArrayType(type: ArrayConstructor | Float32ArrayConstructor): void;
}
declare module 'gl-matrix/esm/index.js' {
  export * from 'gl-matrix';
}
