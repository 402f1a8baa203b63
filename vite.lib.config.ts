/**
 * `npm run build:lib`: src/math and src/interop as ES modules with their type declarations, in dist-lib/,
 * for a lecturer's own page, an Observable notebook or Node:
 *   math.js                the whole math module (vec3, quat, mat3, mat4, euler, axisAngle, camera, arcball)
 *   interop/three.js       imports `three` (a peer: never bundled) and ./math.js
 *   interop/gl-matrix.js   imports `gl-matrix` (a peer) and ./math.js
 *   *.d.ts beside them, package.json (ES module, its exports and peers).
 *   math.iife.js           the same math module as a classic script: a global `rotations` (a page opened from
 *                          file://, where browsers refuse ES modules, or a notebook's HTML); math.iife.d.ts its type.
 * Not minified: a reader may open it. No DOM: tsconfig.lib.json type-checks it without the DOM library.
 */
import type { Plugin } from 'vite';
import { build, defineConfig } from 'vite';
import ts from 'typescript';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, relative, resolve } from 'node:path';

const here = import.meta.dirname;
const src = resolve(here, 'src');
const PEERS = ['three', 'gl-matrix'];

/**
 * The sources import `./vec3` and `../math` (bundler resolution); a declaration read by Node's
 * resolution (TypeScript's `node16`/`nodenext`, as a Node user has) needs `./vec3.js` and `../math/index.js`.
 */
function withJsExtensions(text: string, sourceFile: string): string {
  // comments are kept as they are (a JSDoc example may show an import)
  return text.replace(
    /(\/\*[\s\S]*?\*\/)|(from\s+|import\()(['"])(\.{1,2}\/[^'"]*)\3/g,
    (all, comment?: string, head?: string, quote?: string, spec?: string) => {
      if (comment !== undefined || head === undefined || spec === undefined) return all;
      const target = resolve(dirname(sourceFile), spec);
      const file = existsSync(`${target}.ts`)
        ? `${spec}.js`
        : existsSync(resolve(target, 'index.ts'))
          ? `${spec}/index.js`
          : null;
      if (file === null) throw new Error(`build:lib: cannot resolve ${spec} from ${sourceFile}`);
      return `${head}${quote}${file}${quote}`;
    },
  );
}

/** After the bundle: the declarations (tsc with tsconfig.lib.json, which also fails on any type error) and package.json. */
function declarations(): Plugin {
  let outDir = '';
  return {
    name: 'lib-declarations',
    apply: 'build',
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir);
    },
    closeBundle() {
      const parsed = ts.getParsedCommandLineOfConfigFile(
        resolve(here, 'tsconfig.lib.json'),
        {},
        {
          ...ts.sys,
          onUnRecoverableConfigFileDiagnostic: (d) => {
            throw new Error(ts.flattenDiagnosticMessageText(d.messageText, '\n'));
          },
        },
      );
      if (!parsed) throw new Error('build:lib: cannot read tsconfig.lib.json');
      const program = ts.createProgram(parsed.fileNames, { ...parsed.options, declarationDir: outDir });
      const emitted = program.emit(undefined, (fileName, text, _bom, _onError, sources) => {
        const source = sources?.[0]?.fileName ?? resolve(src, relative(outDir, fileName).replace(/\.d\.ts$/, '.ts'));
        mkdirSync(dirname(fileName), { recursive: true });
        writeFileSync(fileName, withJsExtensions(text, source));
      });
      const diagnostics = [...ts.getPreEmitDiagnostics(program), ...emitted.diagnostics];
      if (diagnostics.length > 0) {
        const host = {
          getCanonicalFileName: (f: string) => f,
          getCurrentDirectory: () => here,
          getNewLine: () => '\n',
        };
        throw new Error(`build:lib: type errors\n${ts.formatDiagnostics(diagnostics, host)}`);
      }
      // math.js's types are math/index.d.ts: one line beside it, so that `import … from './math.js'` finds them
      writeFileSync(resolve(outDir, 'math.d.ts'), "export * from './math/index.js';\n");
      const root = JSON.parse(readFileSync(resolve(here, 'package.json'), 'utf8')) as {
        version: string;
        dependencies: Record<string, string>;
      };
      const pkg = {
        name: 'rotations-math',
        version: root.version,
        description:
          'The math of the 3D rotations lecture companion: quaternions, matrices, Euler angles, axis-angle, camera, ArcBall.',
        type: 'module',
        sideEffects: false,
        exports: {
          '.': { types: './math.d.ts', default: './math.js' },
          './three': { types: './interop/three.d.ts', default: './interop/three.js' },
          './gl-matrix': { types: './interop/gl-matrix.d.ts', default: './interop/gl-matrix.js' },
        },
        peerDependencies: Object.fromEntries(PEERS.map((name) => [name, root.dependencies[name]])),
        peerDependenciesMeta: Object.fromEntries(PEERS.map((name) => [name, { optional: true }])),
      };
      writeFileSync(resolve(outDir, 'package.json'), `${JSON.stringify(pkg, null, 2)}\n`);
    },
  };
}

/**
 * After the ES build, into the same folder: math.iife.js, one classic script that sets the global `rotations` (a
 * second build, as Vite's library mode makes an IIFE of one entry only), and its declaration.
 */
function classicScript(): Plugin {
  let outDir = '';
  return {
    name: 'lib-classic-script',
    apply: 'build',
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir);
    },
    async closeBundle() {
      await build({
        configFile: false,
        publicDir: false,
        logLevel: 'warn',
        build: {
          outDir,
          emptyOutDir: false,
          target: 'es2022',
          minify: false,
          lib: {
            entry: resolve(src, 'math/index.ts'),
            formats: ['iife'],
            name: 'rotations',
            fileName: () => 'math.iife.js',
          },
        },
      });
      writeFileSync(
        resolve(outDir, 'math.iife.d.ts'),
        [
          "// math.iife.js's global, as a <script src> sets it",
          'declare global {',
          "  const rotations: typeof import('./math/index.js');",
          '}',
          'export {};',
          '',
        ].join('\n'),
      );
    },
  };
}

/** interop's `import … from '../math'` stays an import of ../math.js, so that math.js holds the one copy of the module. */
function mathAsImport(): Plugin {
  return {
    name: 'lib-math-as-import',
    enforce: 'pre',
    resolveId(source, importer) {
      if (source === '../math' && importer && dirname(importer) === resolve(src, 'interop'))
        return { id: '../math.js', external: true };
      return null;
    },
  };
}

export default defineConfig({
  publicDir: false,
  plugins: [mathAsImport(), declarations(), classicScript()],
  build: {
    outDir: resolve(here, 'dist-lib'),
    emptyOutDir: true,
    target: 'es2022',
    minify: false,
    lib: {
      entry: {
        math: resolve(src, 'math/index.ts'),
        'interop/three': resolve(src, 'interop/three.ts'),
        'interop/gl-matrix': resolve(src, 'interop/gl-matrix.ts'),
      },
      formats: ['es'],
      fileName: (_format, name) => `${name}.js`,
    },
    rolldownOptions: {
      external: (id) => PEERS.some((peer) => id === peer || id.startsWith(`${peer}/`)),
    },
  },
});
