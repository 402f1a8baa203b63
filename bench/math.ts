/**
 * `npm run bench`, math part: ns/op of our functions next to three.js and gl-matrix (float64) in the
 * same process, interleaved, median of rounds. All three are bundled the same way (bench/vite.config.ts)
 * and run by plain Node, so no one pays for a test runner's module wrappers. Each op against its budget (issue 24:
 * ≤ 1.0× the faster peer returning a new value, see BUDGET); with `--check` the process exits with 1 when one is over. `--only=…`: see ONLY.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import * as THREE from 'three';
import { mat3 as glMat3, mat4 as glMat4, quat as glQuat, vec3 as glVec3 } from '../tests/unit/gl64';
import { euler, mat3, mat4, quat, type Mat4, type Quat, type Vec3 } from '../src/math';
import { mat4ToThree, quatToThree } from '../src/interop/three';
import { seeded } from '../tests/unit/helpers';
import { check, generate } from '../src/exercises';

const N = 1024;
const random = seeded(42);
const qs: Quat[] = Array.from({ length: N }, () =>
  quat.normalize([random() - 0.5, random() - 0.5, random() - 0.5, random() - 0.5]),
);
const vs: Vec3[] = Array.from({ length: N }, () => [random() * 4 - 2, random() * 4 - 2, random() * 4 - 2]);
const es: Vec3[] = Array.from({ length: N }, () => [random() * 6 - 3, random() * 3 - 1.5, random() * 6 - 3]);
const ts = Array.from({ length: N }, () => random());
const m3s = qs.map(mat3.fromQuat);
const m4s: Mat4[] = qs.map((q, i) =>
  mat4.compose(
    vs[i]!,
    mat3.multiply(
      mat3.fromQuat(q),
      mat3.fromRows([
        [1.5, 0.2, 0],
        [0, 0.8, 0],
        [0.1, 0, 1.2],
      ]),
    ),
  ),
);

/** N + 1 keys, aligned, and their SQUAD control points: segment i runs from key i to key i + 1. */
const sq = quat.squadControls([...qs, qs[0]!]);

const three = {
  q: qs.map(quatToThree),
  v: vs.map((v) => new THREE.Vector3(...v)),
  e: es.map((e) => new THREE.Euler(e[0], e[1], e[2], 'XYZ')),
  m4: m4s.map(mat4ToThree),
  r4: m3s.map((m) => mat4ToThree(mat4.fromMat3(m))),
};
const gl = {
  q: qs.map((q) => [...q]),
  v: vs.map((v) => [...v]),
  m3: m3s.map((m) => [0, 1, 2].flatMap((c) => [m[c]!, m[3 + c]!, m[6 + c]!])),
  m4: m4s.map((m) => Array.from(mat4.toColumnMajor(m))),
  sqKeys: sq.keys.map((q) => [...q]),
  sqControls: sq.controls.map((q) => [...q]),
};
const DEG = 180 / Math.PI;

type Op = (i: number) => number;
type Sum = (r: ArrayLike<number>) => number;
/**
 * The sum of a whole result of `size` entries, read at fixed indices as a caller reads `q[3]` or `m[12]`, so that
 * no implementation has part of its work optimized away, and each is read alike (three.js's objects by their
 * fields, `q4` and `v3`): a new function for each implementation (see `fresh`), so that its reads see one kind of
 * array (ours, three.js's `.elements` or gl-matrix's typed array), not all of them.
 */
const sumFor = (label: string, size: number): Sum =>
  fresh<Sum>(label, `return (r) => ${Array.from({ length: size }, (_, k) => `r[${k}]`).join(' + ')};`);
/**
 * `new Function(source)()`, its source made unique by a comment: V8 caches the code *and the type feedback* of an
 * eval'd source, so that the same text twice gives functions that share one feedback vector (their calls then
 * see every op, and inline none).
 */
function fresh<T>(label: string, body: string, ...args: [string, unknown][]): T {
  return new Function(...args.map(([name]) => name), `// ${label}\n${body}`)(...args.map(([, value]) => value)) as T;
}
const q4 = (q: THREE.Quaternion) => q.x + q.y + q.z + q.w;
const v3 = (v: THREE.Vector3 | THREE.Euler) => v.x + v.y + v.z;
/**
 * A peer's op, `out` giving the object it writes its result into: the same one every call (how the
 * peers are used in place), or a new one (the contract ours has: every call returns a new value).
 */
type Peer<T> = { readonly create: () => T; readonly op: (all: Sum, out: () => T) => Op };
const peer = <T>(create: () => T, op: (all: Sum, out: () => T) => Op): Peer<unknown> =>
  ({ create, op }) as Peer<unknown>;
/** Each op is made with its own `all` (see `sumFor`). */
const cases: { name: string; size: number; ours: (all: Sum) => Op; three?: Peer<unknown>; gl?: Peer<unknown> }[] = [
  {
    name: 'quat.multiply',
    size: 4,
    ours: (all) => (i) => all(quat.multiply(qs[i]!, qs[(i + 1) & 1023]!)),
    three: peer(
      () => new THREE.Quaternion(),
      (_, out) => (i) => q4(out().multiplyQuaternions(three.q[i]!, three.q[(i + 1) & 1023]!)),
    ),
    gl: peer(glQuat.create, (all, out) => (i) => all(glQuat.multiply(out(), gl.q[i]!, gl.q[(i + 1) & 1023]!))),
  },
  {
    name: 'quat.rotate',
    size: 3,
    ours: (all) => (i) => all(quat.rotate(qs[i]!, vs[i]!)),
    three: peer(
      () => new THREE.Vector3(),
      (_, out) => (i) => v3(out().copy(three.v[i]!).applyQuaternion(three.q[i]!)),
    ),
    gl: peer(glVec3.create, (all, out) => (i) => all(glVec3.transformQuat(out(), gl.v[i]!, gl.q[i]!))),
  },
  {
    name: 'quat.slerp',
    size: 4,
    ours: (all) => (i) => all(quat.slerp(qs[i]!, qs[(i + 1) & 1023]!, ts[i]!)),
    three: peer(
      () => new THREE.Quaternion(),
      (_, out) => (i) => q4(out().slerpQuaternions(three.q[i]!, three.q[(i + 1) & 1023]!, ts[i]!)),
    ),
    gl: peer(glQuat.create, (all, out) => (i) => all(glQuat.slerp(out(), gl.q[i]!, gl.q[(i + 1) & 1023]!, ts[i]!))),
  },
  {
    // SQUAD as it is used: consecutive keys sign-aligned, each with its control point (quat.squadControls). gl-matrix's
    // sqlerp(a, b, c, d, t) is squad(a, d, b, c, t); three.js has none.
    name: 'quat.squad',
    size: 4,
    ours: (all) => (i) => all(quat.squad(sq.keys[i]!, sq.keys[i + 1]!, sq.controls[i]!, sq.controls[i + 1]!, ts[i]!)),
    gl: peer(
      glQuat.create,
      (all, out) => (i) =>
        all(glQuat.sqlerp(out(), gl.sqKeys[i]!, gl.sqControls[i]!, gl.sqControls[i + 1]!, gl.sqKeys[i + 1]!, ts[i]!)),
    ),
  },
  {
    name: 'quat.fromMat3',
    size: 4,
    ours: (all) => (i) => all(quat.fromMat3(m3s[i]!)),
    three: peer(
      () => new THREE.Quaternion(),
      (_, out) => (i) => q4(out().setFromRotationMatrix(three.r4[i]!)),
    ),
    gl: peer(glQuat.create, (all, out) => (i) => all(glQuat.fromMat3(out(), gl.m3[i]!))),
  },
  {
    name: 'quat.fromEuler',
    size: 4,
    ours: (all) => (i) => all(quat.fromEuler(es[i]!, 'XYZ')),
    three: peer(
      () => new THREE.Quaternion(),
      (_, out) => (i) => q4(out().setFromEuler(three.e[i]!)),
    ),
    gl: peer(
      glQuat.create,
      (all, out) => (i) => all(glQuat.fromEuler(out(), es[i]![0] * DEG, es[i]![1] * DEG, es[i]![2] * DEG, 'xyz')),
    ),
  },
  {
    name: 'euler.fromMat3',
    size: 3,
    ours: (all) => (i) => all(euler.fromMat3(m3s[i]!, 'XYZ')),
    three: peer(
      () => new THREE.Euler(),
      (_, out) => (i) => v3(out().setFromRotationMatrix(three.r4[i]!, 'XYZ')),
    ),
  },
  {
    name: 'mat4.multiply',
    size: 16,
    ours: (all) => (i) => all(mat4.multiply(m4s[i]!, m4s[(i + 1) & 1023]!)),
    three: peer(
      () => new THREE.Matrix4(),
      (all, out) => (i) => all(out().multiplyMatrices(three.m4[i]!, three.m4[(i + 1) & 1023]!).elements),
    ),
    gl: peer(glMat4.create, (all, out) => (i) => all(glMat4.multiply(out(), gl.m4[i]!, gl.m4[(i + 1) & 1023]!))),
  },
  {
    name: 'mat4.invert',
    size: 16,
    ours: (all) => (i) => all(mat4.invert(m4s[i]!)),
    three: peer(
      () => new THREE.Matrix4(),
      (all, out) => (i) => all(out().copy(three.m4[i]!).invert().elements),
    ),
    gl: peer(glMat4.create, (all, out) => (i) => all(glMat4.invert(out(), gl.m4[i]!)!)),
  },
  {
    name: 'mat3.normalMatrix',
    size: 9,
    ours: (all) => (i) => all(mat3.normalMatrix(m4s[i]!)),
    three: peer(
      () => new THREE.Matrix3(),
      (all, out) => (i) => all(out().getNormalMatrix(three.m4[i]!).elements),
    ),
    gl: peer(glMat3.create, (all, out) => (i) => all(glMat3.normalFromMat4(out(), gl.m4[i]!)!)),
  },
];

let sink = 0;
/**
 * A timing loop of its own for each op (its own source, see `fresh`, so that its call to `op` stays
 * monomorphic and is inlined, as in real code), returning ns of CPU time per call: the process's CPU
 * time, not the wall clock, so that other processes on a shared machine do not count.
 */
function timer(label: string, op: Op): (loops: number) => number {
  const loop = fresh<(loops: number) => number>(
    label,
    `return function (loops) {
    let s = 0;
    for (let l = 0; l < loops; l++) for (let i = 0; i < N; i++) s += op(i);
    return s;
  }`,
    ['op', op],
    ['N', N],
  );
  return (loops) => {
    const start = process.cpuUsage();
    sink += loop(loops);
    const { user, system } = process.cpuUsage(start);
    return ((user + system) * 1e3) / (loops * N);
  };
}
const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)]!;

/**
 * The budget (issue 24): every op at most as slow as the faster of three.js and gl-matrix doing the same work,
 * that is returning a new value as ours does (`src/math` is pure: a result is never written into an argument).
 * The peers in place, writing into one object made before the loop, are printed beside it: the gap between the
 * two columns is the cost of the new array, which ours pays by its contract.
 */
const BUDGET = 1.0;
const CHECK = process.argv.includes('--check');
/** `--only=slerp,euler`: the ops whose names contain one of these, and no exercises (while working on an op). */
const ONLY = process.argv
  .find((a) => a.startsWith('--only='))
  ?.slice('--only='.length)
  .split(',');
const over: string[] = [];
type Who = 'three' | 'gl';
/** ns/op of each implementation of `c`: ours, and each peer in place and with a new result, interleaved rounds. */
function measure(
  c: (typeof cases)[number],
): { ours: number } & Partial<Record<`${Who} ${'in place' | 'new'}`, number>> {
  const impls: [string, (loops: number) => number][] = [
    [`${c.name} ours`, timer(`${c.name} ours`, c.ours(sumFor(`${c.name} ours`, c.size)))],
  ];
  for (const who of ['three', 'gl'] as const) {
    const p = c[who];
    if (p === undefined) continue;
    const kept = p.create();
    for (const [how, out] of [
      ['in place', () => kept],
      ['new', p.create],
    ] as const) {
      const label = `${c.name} ${who} ${how}`;
      impls.push([`${who} ${how}`, timer(label, p.op(sumFor(label, c.size), out))]);
    }
  }
  for (const [, time] of impls) time(300); // warm up every implementation before measuring any
  const samples = impls.map(() => [] as number[]);
  for (let round = 0; round < 15; round++) impls.forEach(([, time], k) => samples[k]!.push(time(200)));
  const result: Record<string, number> = {};
  impls.forEach(([key], k) => (result[k === 0 ? 'ours' : key] = median(samples[k]!)));
  return result as { ours: number };
}
{
  const rows: string[] = [];
  for (const c of cases.filter((c) => !ONLY || ONLY.some((o) => c.name.includes(o)))) {
    const m = measure(c);
    const fastest = (how: 'in place' | 'new') =>
      Math.min(...(['three', 'gl'] as const).flatMap((who) => m[`${who} ${how}`] ?? []));
    const cell = (x?: number) => (x === undefined ? '—' : x.toFixed(1));
    const ratio = m.ours / fastest('new');
    if (ratio > BUDGET) over.push(`${c.name} ${ratio.toFixed(2)}×`);
    rows.push(
      `| ${c.name} | ${cell(m.ours)} | ${cell(m['three new'])} | ${cell(m['gl new'])} | ${ratio.toFixed(2)}× | ${ratio > BUDGET ? 'over' : 'ok'} | ${cell(m['three in place'])} | ${cell(m['gl in place'])} | ${(m.ours / fastest('in place')).toFixed(2)}× |`,
    );
  }
  const table = [
    `| op | ours ns/op | three.js, new result | gl-matrix (f64), new result | ours / faster peer | ≤ ${BUDGET.toFixed(1)}× | three.js in place | gl-matrix in place | ours / faster in place |`,
    '|---|---:|---:|---:|---:|---|---:|---:|---:|',
    ...rows,
  ].join('\n');
  mkdirSync('bench/results', { recursive: true });
  writeFileSync('bench/results/math.md', `${table}\n`);
  process.stdout.write(
    `Math, ns/op of CPU time (median of 15 rounds; budget: ≤ ${BUDGET.toFixed(1)}× the faster peer returning a new value, as ours does)\n${table}\n(checksum ${sink.toExponential(3)})\n`,
  );
}

// The exercises: what one Check costs (an expression is parsed once and evaluated at 4 instances).
if (!ONLY) {
  const ids = ['quat-product', 'matrix-to-euler', 'rotate-about-point', 'inverse-srt-expr'];
  const rows = ids.map((id) => {
    const instances = Array.from({ length: 64 }, (_, k) => generate(id, k + 1));
    const time = timer(`check ${id}`, (i) => (check(instances[i & 63]!, instances[i & 63]!.answer).correct ? 1 : 0));
    time(20);
    const samples = Array.from({ length: 9 }, () => time(10));
    return `| check(${id}) | ${(median(samples) / 1000).toFixed(1)} |`;
  });
  const table = ['| exercise | µs per Check |', '|---|---:|', ...rows].join('\n');
  writeFileSync('bench/results/exercises.md', `${table}\n`);
  process.stdout.write(`\nExercises, one Check (median of 9 rounds; a keypress budget is 16 ms)\n${table}\n`);
}

if (over.length > 0) {
  process.stdout.write(`\nOver the budget (≤ ${BUDGET.toFixed(1)}× the faster peer): ${over.join(', ')}\n`);
  if (CHECK) process.exitCode = 1;
}
