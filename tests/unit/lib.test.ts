/**
 * The math module as a library (`npm run build:lib`) and its API reference (TypeDoc): built here, fresh,
 * then the built files are imported (not src/), and TypeDoc's JSON is checked against math-api.md.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { execFile } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { promisify } from 'node:util';
import { runInNewContext } from 'node:vm';
import * as THREE from 'three';

const run = promisify(execFile);
const root = resolve(import.meta.dirname, '../..');
const bin = (name: string) => resolve(root, 'node_modules', name);
// Inside the checkout (node_modules/.cache), so that the built interop resolves `three` as a user's would.
mkdirSync(resolve(root, 'node_modules/.cache'), { recursive: true });
const work = mkdtempSync(resolve(root, 'node_modules/.cache/lib-test-'));
const out = resolve(work, 'dist-lib');
const jsonFile = resolve(work, 'api.json');

beforeAll(async () => {
  await Promise.all([
    run(
      process.execPath,
      [bin('vite/bin/vite.js'), 'build', '--config', 'vite.lib.config.ts', '--outDir', out, '--logLevel', 'warn'],
      { cwd: root },
    ),
    run(process.execPath, [bin('typedoc/bin/typedoc'), '--json', jsonFile, '--logLevel', 'Warn'], { cwd: root }),
  ]);
}, 180_000);
afterAll(() => rmSync(work, { recursive: true, force: true }));

describe('build:lib', () => {
  it('math.js: the quaternion product, as the lecture writes it', async () => {
    const { quat } = await import(pathToFileURL(resolve(out, 'math.js')).href);
    // q1 q2 = (w1 s2 + w2 s1 + s1 × s2, w1 w2 − s1 · s2) with s1 = (1, 2, 3), w1 = 4, s2 = (5, 6, 7), w2 = 8
    expect(quat.multiply([1, 2, 3, 4], [5, 6, 7, 8])).toEqual([24, 48, 48, -6]);
    expect(quat.multiply([1, 0, 0, 0], [0, 1, 0, 0])).toEqual([0, 0, 1, 0]); // i j = k
  });

  it('math.iife.js: a classic script (no import, no export) whose global rotations is the same module', () => {
    const code = readFileSync(resolve(out, 'math.iife.js'), 'utf8');
    expect(code).not.toMatch(/^\s*(import|export)\b/m);
    const page: { rotations?: { quat: { multiply(a: number[], b: number[]): number[] } } } = {};
    runInNewContext(code, page); // as a <script src> runs it: its top-level var is the global's property
    expect(page.rotations!.quat.multiply([1, 2, 3, 4], [5, 6, 7, 8])).toEqual([24, 48, 48, -6]);
    expect(readFileSync(resolve(out, 'math.iife.d.ts'), 'utf8')).toContain(
      "const rotations: typeof import('./math/index.js');",
    );
  });

  it('interop/three.js: mat4ToThree equals three.js set() row by row, three.js not bundled', async () => {
    const { mat4 } = await import(pathToFileURL(resolve(out, 'math.js')).href);
    const { mat4ToThree, mat4FromThree } = await import(pathToFileURL(resolve(out, 'interop/three.js')).href);
    const rows = [
      [1, 2, 3, 4],
      [5, 6, 7, 8],
      [9, 10, 11, 12],
      [0, 0, 0, 1],
    ];
    const m = mat4ToThree(mat4.fromRows(rows));
    expect(m.isMatrix4).toBe(true);
    expect(m.elements).toEqual(new THREE.Matrix4().set(...(rows.flat() as Parameters<THREE.Matrix4['set']>)).elements);
    expect(mat4.toRows(mat4FromThree(m))).toEqual(rows);
    const threeJs = readFileSync(resolve(out, 'interop/three.js'), 'utf8');
    expect(threeJs).toMatch(/^import \* as THREE from "three";$/m);
    expect(threeJs).toMatch(/from "\.\.\/math\.js";$/m);
    expect(threeJs.length).toBeLessThan(10_000); // three.js itself is ≈ 1 MB
    const mathJs = readFileSync(resolve(out, 'math.js'), 'utf8');
    expect(mathJs).not.toMatch(/\bimport\b|\bdocument\b|\bwindow\b/);
  });

  it('plain Node imports it (no test runner in between)', async () => {
    const script =
      `const { quat } = await import(${JSON.stringify(pathToFileURL(resolve(out, 'math.js')).href)});` +
      `const { mat4ToGl } = await import(${JSON.stringify(pathToFileURL(resolve(out, 'interop/gl-matrix.js')).href)});` +
      'const { mat4 } = await import(' +
      JSON.stringify(pathToFileURL(resolve(out, 'math.js')).href) +
      ');' +
      'console.log(JSON.stringify([quat.multiply([1, 2, 3, 4], [5, 6, 7, 8]), Array.from(mat4ToGl(mat4.fromTranslation([1, 2, 3])))]));';
    const { stdout } = await run(process.execPath, ['--input-type=module', '-e', script], { cwd: root });
    expect(JSON.parse(stdout)).toEqual([
      [24, 48, 48, -6],
      [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1],
    ]);
  });

  it('type declarations beside the modules, with Node-resolvable imports, and a package.json', () => {
    const read = (file: string) => readFileSync(resolve(out, file), 'utf8');
    expect(read('math.d.ts')).toContain("export * from './math/index.js';");
    expect(read('math/index.d.ts')).toContain("export * as quat from './quat.js';");
    expect(read('math/quat.d.ts')).toContain('export declare function multiply(a: Quat, b: Quat): Quat;');
    expect(read('math/types.d.ts')).toContain('export type Quat = readonly [number, number, number, number];');
    expect(read('interop/three.d.ts')).toContain('export declare function mat4ToThree(m: Mat4): THREE.Matrix4;');
    expect(read('interop/three.d.ts')).toContain("from '../math/index.js';");
    expect(read('interop/gl-matrix.d.ts')).toContain('export declare function mat4ToGl(');
    for (const file of [
      'math/vec3.d.ts',
      'math/mat3.d.ts',
      'math/mat4.d.ts',
      'math/euler.d.ts',
      'math/axisAngle.d.ts',
      'math/camera.d.ts',
      'math/arcball.d.ts',
    ]) {
      expect(existsSync(resolve(out, file)), file).toBe(true);
      expect(read(file), file).not.toMatch(/from '\.[^']*(?<!\.js)'/); // every relative import ends in .js
    }
    const pkg = JSON.parse(read('package.json'));
    expect(pkg).toMatchObject({ type: 'module', exports: { '.': { types: './math.d.ts', default: './math.js' } } });
    expect(Object.keys(pkg.peerDependencies)).toEqual(['three', 'gl-matrix']);
  });
});

/** The public names of math-api.md: the types, `namespace.name` of each function, the interop functions. */
function contractNames(text: string): string[] {
  // words in code spans that are not names: the slide's `sqrt(1 + trace)`, lookAt's argument `up`
  const notNames = new Set(['quat.sqrt', 'camera.up']);
  const names = new Set<string>();
  let section: string | null = null;
  for (const line of text.split('\n')) {
    if (line.startsWith('## ')) section = /Types/.test(line) ? 'types' : /Interop/.test(line) ? 'interop' : null;
    const namespace = /^(vec3|quat|mat3|mat4|euler|axisAngle|camera|arcball):/.exec(line);
    if (namespace) section = namespace[1]!;
    if (section === null) continue;
    for (const [, span] of line.matchAll(/`([^`]+)`/g)) {
      if (section === 'types') {
        const type = /^([A-Z]\w*)\b/.exec(span!)?.[1];
        if (type) names.add(type);
        continue;
      }
      const words = /^[a-z]\w*( [a-z]\w*)+$/.test(span!) ? span!.split(' ') : [/^([a-z]\w*)(\(|$)/.exec(span!)?.[1]];
      for (const word of words) {
        const name = section === 'interop' ? word : `${section}.${word}`;
        if (word && !notNames.has(name!)) names.add(name!);
      }
    }
  }
  return [...names];
}

interface Reflection {
  name: string;
  kind: number;
  comment?: Comment;
  signatures?: { comment?: Comment }[];
  children?: Reflection[];
}
interface Comment {
  summary: { text: string }[];
}

describe('API reference', () => {
  it('every public name of math-api.md is in TypeDoc’s output, with a comment', () => {
    const contract = readFileSync(resolve(root, 'tests/fixtures/math-api.md'), 'utf8');
    const names = contractNames(contract);
    expect(names).toEqual(
      expect.arrayContaining([
        'Quat',
        'AxisAngle',
        'vec3.lerp',
        'quat.multiply',
        'mat4.interpolateAffine',
        'arcball.rotation',
        'eulerToThree',
        'mat4FromGl',
      ]),
    );
    expect(names.length).toBeGreaterThan(70);
    const project = JSON.parse(readFileSync(jsonFile, 'utf8')) as Reflection;
    const summary = (c?: Comment) =>
      (c?.summary ?? [])
        .map((part) => part.text)
        .join('')
        .trim();
    const documented = new Map<string, string>();
    const walk = (node: Reflection, path: string[]) => {
      for (const child of node.children ?? []) {
        const name = [...path, child.name].join('.');
        documented.set(
          name,
          [summary(child.comment), ...(child.signatures ?? []).map((s) => summary(s.comment))].join(' ').trim(),
        );
        walk(child, child.kind === 2 /* module: math, interop/three, interop/gl-matrix */ ? [] : [...path, child.name]);
      }
    };
    walk(project, []);
    const missing = names.filter((name) => !documented.has(name));
    const undocumented = names.filter((name) => documented.get(name) === '');
    expect({ missing, undocumented }).toEqual({ missing: [], undocumented: [] });
  });
});
