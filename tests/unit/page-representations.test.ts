import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { axisAngle, euler, mat3, quat, type Vec3 } from '../../src/math';
import {
  DEFAULT_STATE,
  derive,
  applyNamed,
  parse,
  quatFromOrder,
  quatInOrder,
  rotationOf,
  serialize,
  typedMatrix,
  withAngle,
  withAxisAngle,
  withConvention,
  withMatrix,
  withQuat,
  withRotation,
  withRotationVector,
} from '../../src/pages/representations/state';
import { maxDiff, quatDiff, unitQuat } from './helpers';

const params = (s: string) => new URLSearchParams(s);

describe('representations: URL state', () => {
  it('defaults with no parameters, nothing ignored', () => {
    expect(parse(params(''))).toEqual({ state: DEFAULT_STATE, ignored: [] });
  });
  it('round-trips through serialize → parse', () => {
    fc.assert(
      fc.property(unitQuat, fc.constantFrom(...euler.CONVENTIONS), fc.boolean(), (q, convention, passive) => {
        const state = withRotation({ ...DEFAULT_STATE, convention, passive }, q);
        const back = parse(serialize(state));
        expect(back.ignored).toEqual([]);
        expect(back.state.convention).toBe(convention);
        expect(back.state.passive).toBe(passive);
        expect(maxDiff(back.state.anglesDeg, state.anglesDeg)).toBeLessThanOrEqual(1e-6);
      }),
      { numRuns: 300 },
    );
  });
  it('ignores garbage with a reason, keeps the rest', () => {
    const { state, ignored } = parse(params('conv=xYz&euler=<script>alert(1)</script>&passive=yes&layout=1e999'));
    expect(state).toEqual(DEFAULT_STATE);
    expect(ignored.map((i) => i.name).sort()).toEqual(['conv', 'euler', 'layout', 'passive']);
    expect(parse(params('euler=1e999,0,0')).ignored[0]!.name).toBe('euler');
    expect(parse(params('euler=NaN,0,0')).state.anglesDeg).toEqual(DEFAULT_STATE.anglesDeg);
  });
  it('keeps angles outside the sliders as written (issue 21, item 1), the rotation theirs', () => {
    const { state } = parse(params('conv=XYZ&euler=400,100,-200'));
    expect(state.anglesDeg).toEqual([400, 100, -200]);
    const same = mat3.fromEuler(
      [400, 100, -200].map((x) => (x * Math.PI) / 180) as unknown as [number, number, number],
      'XYZ',
    );
    expect(maxDiff(derive(state).R, same)).toBeLessThanOrEqual(1e-12);
  });
});

describe('representations: a set-state message (applyNamed)', () => {
  it('conv alone keeps the orientation, as the select does; conv with euler reads the angles in it', () => {
    const current = withMatrix(
      { ...DEFAULT_STATE, anglesDeg: [5, 60, 15] },
      mat3.fromRows([
        [2, 0, 0],
        [0, 1, 0],
        [0, 0, 1],
      ]),
    );
    const named = (s: string) => new Set(s.split(','));
    const parsed = (query: string) => {
      const p = serialize(current);
      for (const [k, v] of new URLSearchParams(query)) p.set(k, v);
      return parse(p).state;
    };
    const kept = applyNamed(current, parsed('conv=zyx'), named('conv'));
    expect(kept.convention).toBe('zyx');
    expect(quatDiff(derive(kept).q, derive(current).q)).toBeLessThanOrEqual(1e-12);
    expect(kept.typed).toBe(current.typed); // the same rotation: the typed M stays
    expect(applyNamed(current, parsed('passive=1'), named('passive'))).toMatchObject({
      passive: true,
      anglesDeg: current.anglesDeg,
      typed: current.typed,
    });
    const moved = applyNamed(current, parse(new URLSearchParams('conv=zyx&euler=1,2,3')).state, named('conv,euler'));
    expect(moved).toMatchObject({ convention: 'zyx', anglesDeg: [1, 2, 3], typed: null });
  });
});

describe('representations: transitions and derive', () => {
  it('changing the convention keeps the rotation', () => {
    fc.assert(
      fc.property(unitQuat, fc.constantFrom(...euler.CONVENTIONS), (q, c) => {
        const before = withRotation(DEFAULT_STATE, q);
        expect(quatDiff(derive(withConvention(before, c)).q, derive(before).q)).toBeLessThanOrEqual(1e-12);
      }),
      { numRuns: 300 },
    );
  });
  it('a slider changes one angle; passive shows Rᵀ', () => {
    const s = withAngle(DEFAULT_STATE, 1, 90);
    expect(s.anglesDeg).toEqual([30, 90, 45]);
    const d = derive({ ...s, passive: true });
    expect(maxDiff(d.shown, mat3.transpose(d.R))).toBe(0);
    expect(d.lockedCombination).toBe('α + γ');
    expect(derive(withAngle(DEFAULT_STATE, 1, -90)).lockedCombination).toBe('α − γ');
    expect(derive(DEFAULT_STATE).lockedCombination).toBeNull();
  });
  it('the lecture’s example: at β = 90° only α + γ matters', () => {
    const a = derive({ ...DEFAULT_STATE, anglesDeg: [10, 90, 50] }).R;
    const b = derive({ ...DEFAULT_STATE, anglesDeg: [35, 90, 25] }).R;
    expect(maxDiff(a, b)).toBeLessThanOrEqual(1e-15);
  });
  it('a typed quaternion: any non-zero one, normalized, its norm kept while the field shows it', () => {
    const s = withQuat(DEFAULT_STATE, [0, 0, 0, 2])!;
    expect(quatDiff(derive(s).q, [0, 0, 0, 1])).toBeLessThanOrEqual(1e-15);
    expect(derive(s).nonUnit).toEqual({ norm: 2, normalized: derive(s).quatShown });
    expect(withQuat(DEFAULT_STATE, [0, 0, 0, 0])).toBeNull();
    expect(withQuat(DEFAULT_STATE, [1e-200, 0, 0, 0])).not.toBeNull();
    expect(derive(withQuat(DEFAULT_STATE, [1e-200, 0, 0, 0])!).nonUnit!.norm).toBe(1e-200);
    expect(derive(withAngle(s, 0, 10)).nonUnit).toBeNull(); // moving anything else forgets what was typed
    expect(withQuat(DEFAULT_STATE, [0, 0, 0.6, 0.8])!.typed).toBeNull();
    expect(
      quatDiff(
        derive(withRotation(DEFAULT_STATE, quat.fromAxisAngle([0, 0, 1], 1))).q,
        quat.fromAxisAngle([0, 0, 1], 1),
      ),
    ).toBeLessThanOrEqual(1e-12);
  });
});

const rows = (r: number[][]) => mat3.fromRows(r);
const REST = [
  [0.7333, 0.4915, -0.4698],
  [0.1441, 0.563, 0.8138],
];

describe('representations: a typed matrix that is not a rotation', () => {
  it('the live checks test M as typed, and fail with its numbers; ‖q‖ is that of the nearest rotation', () => {
    const s = withMatrix(
      { ...DEFAULT_STATE, anglesDeg: [0, 0, 0] },
      rows([
        [2, 0, 0],
        [0, 1, 0],
        [0, 0, 1],
      ]),
    );
    const d = derive(s);
    expect(d.checks.of).toBe('M');
    expect(d.checks.orthogonality).toEqual({ value: 3, pass: false });
    expect(d.checks.determinant).toEqual({ value: 2, pass: false });
    expect(d.checks.norm.pass).toBe(true);
    expect(d.fields).toEqual(
      rows([
        [2, 0, 0],
        [0, 1, 0],
        [0, 0, 1],
      ]),
    ); // the fields keep M
    expect(maxDiff(d.R, mat3.identity())).toBeLessThanOrEqual(1e-15); // the page turns by its nearest rotation
    expect(d.typedMatrix).toMatchObject({ kind: 'stretch', stretches: [2, 1, 1] });
    expect(serialize(s).toString()).toBe(serialize({ ...s, typed: null }).toString()); // typed matrices never go in the URL
  });
  it('a rotation typed to 4 decimals is taken as a rotation (the fields then show R, checked)', () => {
    const s = withMatrix(
      DEFAULT_STATE,
      rows([
        [0.7071, -0.7071, 0],
        [0.7071, 0.7071, 0],
        [0, 0, 1],
      ]),
    );
    expect(s.typed).toBeNull();
    expect(derive(s).checks).toMatchObject({ of: 'R', orthogonality: { pass: true }, determinant: { pass: true } });
  });
  it('passive: the fields hold R, the readout Rᵀ; the typed M stays through a change of view or convention, not a slider', () => {
    const typed = withMatrix(DEFAULT_STATE, rows([[2, 0, 0], ...REST]));
    const d = derive({ ...typed, passive: true });
    expect(d.fields).toEqual(rows([[2, 0, 0], ...REST]));
    expect(maxDiff(d.shown, mat3.transpose(d.R))).toBe(0);
    expect(withConvention(typed, 'zxz').typed).toBe(typed.typed);
    expect(withAngle(typed, 1, 5).typed).toBeNull();
    const plain = derive({ ...DEFAULT_STATE, passive: true });
    expect(plain.fields).toEqual(plain.R);
  });
  it('a huge row 1e20, 0, 0 gives the nearest rotation of the rows below: 38.35° about x, as for 1e6', () => {
    for (const big of [1e6, 1e15, 1e20, 1e300]) {
      const d = derive(withMatrix(DEFAULT_STATE, rows([[big, 0, 0], ...REST])));
      expect((d.axisAngle.angle * 180) / Math.PI, `${big}`).toBeCloseTo(38.35, 2);
      expect(maxDiff(d.axisAngle.axis, [1, 0, 0])).toBeLessThanOrEqual(1e-5); // O(1/s) off x: the true answer
    }
  });
  it('says what the matrix is: zero, rank 1, flat, a reflection (det < 0, a negative stretch) or a stretch', () => {
    expect(
      typedMatrix(
        rows([
          [0, 0, 0],
          [0, 0, 0],
          [0, 0, 0],
        ]),
      ).kind,
    ).toBe('zero');
    expect(
      typedMatrix(
        rows([
          [1, 2, 3],
          [2, 4, 6],
          [-3, -6, -9],
        ]),
      ).kind,
    ).toBe('rank1');
    expect(
      typedMatrix(
        rows([
          [1, 2, 3],
          [2, 4, 6],
          [0, 0, 1],
        ]),
      ).kind,
    ).toBe('flat');
    const mirror = typedMatrix(
      rows([
        [1, 0, 0],
        [0, 1, 0],
        [0, 0, -1],
      ]),
    );
    expect(mirror).toMatchObject({ kind: 'reflection', orthogonality: 0, determinant: -1, stretches: [1, 1, -1] });
    const d = derive(
      withMatrix(
        DEFAULT_STATE,
        rows([
          [1, 0, 0],
          [0, 2, 0],
          [0, 0, -0.5],
        ]),
      ),
    );
    expect(d.typedMatrix).toMatchObject({ kind: 'reflection', stretches: [2, 1, -0.5] });
    expect(mat3.determinant(d.R)).toBeCloseTo(1, 14);
    expect(d.checks.orthogonality.pass).toBe(false);
    expect(
      typedMatrix(
        rows([
          [1e20, 0, 0],
          [0, 1, 0],
          [0, 0, 1],
        ]),
      ).kind,
    ).toBe('stretch'); // graded, not flat
  });
  it('a row 1e±300, 0, 0 is a rotation times a stretch, as 1e20 is: flat only when the rows (and columns) are', () => {
    for (const [first, smallest] of [
      [1e300, 0.6645],
      [-1e300, 0.6645],
      [1e-300, 6.645e-301],
      [1e20, 0.6645],
    ] as const) {
      const m = typedMatrix(rows([[first, 0, 0], ...REST]));
      expect(m.kind, `${first}`).toBe(first < 0 ? 'reflection' : 'stretch');
      expect(Math.abs(m.stretches[2]) / smallest, `${first}`).toBeCloseTo(1, 3);
      expect(m.determinant / first).toBeCloseTo(0.6645, 3);
    }
    expect(
      typedMatrix(
        rows([
          [1e300, 0, 0],
          [0, 1e-300, 0],
          [0, 0, 1],
        ]),
      ).kind,
    ).toBe('stretch'); // det M = 1
    expect(
      typedMatrix(
        rows([
          [1, 1e-20, 0],
          [1, -1e-20, 0],
          [0, 0, 1],
        ]),
      ),
    ).toMatchObject({ kind: 'reflection', determinant: -2e-20 }); // orthogonal columns
  });
  it('flat and rank 1 to the rounding of what was typed: det M and the last stretches are then 0', () => {
    for (const m of [
      [
        [1, 2, 3],
        [4, 5, 6],
        [7, 8, 9],
      ],
      [
        [0.1, 0.2, 0.3],
        [0.4, 0.5, 0.6],
        [0.7, 0.8, 0.9],
      ],
      [
        [1, 2, 3],
        [4, 5, 6],
        [0, 0, 0],
      ],
    ]) {
      const t = typedMatrix(rows(m));
      expect(t, JSON.stringify(m)).toMatchObject({ kind: 'flat', determinant: 0 });
      expect(t.stretches[1]).toBeGreaterThan(0.1);
      expect(t.stretches[2]).toBe(0);
    }
    const line = typedMatrix(
      rows([
        [0.1, 0.2, 0.3],
        [0.2, 0.4, 0.6],
        [0.3, 0.6, 0.9],
      ]),
    );
    expect(line).toMatchObject({ kind: 'rank1', determinant: 0 });
    expect(line.stretches.slice(1)).toEqual([0, 0]);
  });
  it('huge and tiny matrices: judged by their shape; what overflows a double is Infinity, never NaN', () => {
    const huge = typedMatrix(
      rows([
        [1e200, 0, 0],
        [0, 1e200, 1e200],
        [0, -1e200, 1e200],
      ]),
    );
    expect(huge).toMatchObject({ kind: 'stretch', orthogonality: Infinity, determinant: Infinity });
    expect(huge.stretches.map((x) => x / 1e200)).toEqual([Math.SQRT2, Math.SQRT2, 1].map((x) => expect.closeTo(x, 12)));
    const tiny = typedMatrix(
      rows([
        [1e-200, 0, 0],
        [0, 1e-200, 0],
        [0, 0, -1e-200],
      ]),
    );
    expect(tiny).toMatchObject({ kind: 'reflection', orthogonality: 1 });
    expect(tiny.determinant === 0).toBe(true); // −1e-600 underflows: the kind says it is not flat
  });
});

describe('representations: axis-angle as asked, the rotation vector, the quaternion order', () => {
  it('θ up to 360°: the fields keep what was asked, the state and the other forms stay canonical', () => {
    const s = withAxisAngle(DEFAULT_STATE, [0, 0, 2], 270);
    const d = derive(s);
    expect(d.asked).toEqual({ axis: [0, 0, 1], angleDeg: 270 });
    expect(maxDiff(d.axisAngle.axis, [0, 0, -1])).toBeLessThanOrEqual(1e-15);
    expect((d.axisAngle.angle * 180) / Math.PI).toBeCloseTo(90, 12);
    expect(maxDiff(d.rotationVector, [0, 0, -Math.PI / 2])).toBeLessThanOrEqual(1e-15);
    expect(Math.abs(s.anglesDeg[2])).toBeLessThanOrEqual(180);
    expect(derive(withAxisAngle(DEFAULT_STATE, [0, 1, 0], 0)).asked.axis).toEqual([0, 1, 0]); // θ = 0 keeps its axis
    expect(derive(withAxisAngle(DEFAULT_STATE, [0, 1, 0], 360)).asked.angleDeg).toBe(360);
    expect(derive(withAxisAngle(DEFAULT_STATE, [0, 1, 0], 400)).asked.angleDeg).toBeCloseTo(40, 12);
    expect(derive(withAxisAngle(DEFAULT_STATE, [0, 1, 0], -90)).asked.angleDeg).toBe(270);
    expect(derive(DEFAULT_STATE).asked.angleDeg).toBeCloseTo(
      (derive(DEFAULT_STATE).axisAngle.angle * 180) / Math.PI,
      12,
    );
  });
  it('θ = 180°: n and −n give the same rotation; the canonical one (first non-zero component > 0) is shown, and said', () => {
    const n = derive(DEFAULT_STATE).axisAngle.axis; // (0.5905, 0.1131, 0.7991)
    const axes: Vec3[] = [
      n,
      [-n[0], -n[1], -n[2]],
      [1, 2, 3],
      [-1, 2, 0.5],
      [0, -0.6, 0.8],
      [0, 0.6, -0.8],
      [0, 0, -1],
    ];
    for (const convention of euler.CONVENTIONS) {
      for (const axis of axes) {
        const d = derive(withAxisAngle({ ...DEFAULT_STATE, convention }, axis, 180));
        const asked = d.asked.axis;
        const first = asked.find((x) => x !== 0)!;
        const canonical = asked.map((x) => (first > 0 ? x : -x));
        expect(d.halfTurn, `${convention} ${axis}`).toBe(true);
        expect(d.axisAngle.angle).toBe(Math.PI);
        expect(maxDiff(d.axisAngle.axis, canonical), `${convention} ${axis}`).toBeLessThanOrEqual(1e-15);
        expect(
          maxDiff(
            d.rotationVector,
            canonical.map((x) => Math.PI * x),
          ),
          `${convention} ${axis}`,
        ).toBeLessThanOrEqual(1e-14);
        expect(d.q[3]).toBe(0);
        expect(quatDiff(d.q, quat.fromAxisAngle(axis, Math.PI))).toBeLessThanOrEqual(1e-15);
      }
    }
    expect(derive(withAxisAngle(DEFAULT_STATE, [0, 0, 1], 179)).halfTurn).toBe(false);
    expect(derive(withAxisAngle(DEFAULT_STATE, [0, 0, 1], 270)).halfTurn).toBe(false);
    expect(derive({ ...DEFAULT_STATE, anglesDeg: [180, 0, 0] })).toMatchObject({
      halfTurn: true,
      axisAngle: { axis: [1, 0, 0] },
    });
    let halfTurns = 0;
    for (const convention of euler.CONVENTIONS) {
      // sliders at ±180°: the rounding of q picks no sign
      for (const anglesDeg of [
        [180, 0, 180],
        [180, 180, 0],
        [0, 180, -180],
        [-180, 0, 0],
        [90, 180, 90],
      ] as Vec3[]) {
        const s = { ...DEFAULT_STATE, convention, anglesDeg };
        if (Math.abs(rotationOf(s)[3]) > 1e-12) continue; // not a half turn
        halfTurns++;
        const d = derive(s);
        const { axis } = d.axisAngle;
        expect(d.halfTurn, `${convention} ${anglesDeg}`).toBe(true);
        expect(
          axis.find((x) => Math.abs(x) > 1e-12)!,
          `${convention} ${anglesDeg}: ${axis}`,
        ).toBeGreaterThan(0);
      }
    }
    expect(halfTurns).toBeGreaterThan(40);
  });
  it('the rotation vector θn (radians) is one more way in, exact near 0 and π', () => {
    const v: Vec3 = [0, 0, Math.PI / 2];
    expect(
      quatDiff(derive(withRotationVector(DEFAULT_STATE, v)).q, quat.fromAxisAngle([0, 0, 1], Math.PI / 2)),
    ).toBeLessThanOrEqual(1e-12);
    expect(maxDiff(derive(withRotationVector(DEFAULT_STATE, v)).rotationVector, v)).toBeLessThanOrEqual(1e-12);
    expect(maxDiff(derive(withRotationVector(DEFAULT_STATE, [0, 0, 0])).R, mat3.identity())).toBeLessThanOrEqual(1e-15);
    expect(maxDiff(derive(DEFAULT_STATE).rotationVector, axisAngle.toRotationVector(derive(DEFAULT_STATE).q))).toBe(0);
  });
  it('qorder=wxyz: parsed, serialized, and the q field reads and shows w first', () => {
    expect(parse(params('qorder=wxyz')).state.qOrder).toBe('wxyz');
    expect(parse(params('qorder=wxzy')).ignored.map((i) => i.name)).toEqual(['qorder']);
    expect(serialize({ ...DEFAULT_STATE, qOrder: 'wxyz' }).get('qorder')).toBe('wxyz');
    expect(serialize(DEFAULT_STATE).has('qorder')).toBe(false);
    expect(parse(serialize({ ...DEFAULT_STATE, qOrder: 'wxyz' })).state.qOrder).toBe('wxyz');
    const wFirst = { ...DEFAULT_STATE, qOrder: 'wxyz' as const };
    expect(quatDiff(derive(withQuat(wFirst, [1, 0, 0, 0])!).q, [0, 0, 0, 1])).toBeLessThanOrEqual(1e-15);
    const d = derive(wFirst);
    expect(d.quatShown).toEqual([d.q[3], d.q[0], d.q[1], d.q[2]]);
    expect(quatFromOrder(quatInOrder(d.q, 'wxyz'), 'wxyz')).toEqual(d.q);
    expect(derive(withQuat(wFirst, [2, 0, 0, 0])!).nonUnit).toEqual({ norm: 2, normalized: [1, 0, 0, 0] });
  });
});
