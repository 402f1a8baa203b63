/**
 * Shoemake's ArcBall (arcball.shoemake) against the test's own computations: the lecture's projection written
 * out, three.js's Quaternion.setFromAxisAngle for twice the arc, and the product û₂ û₁* of pure quaternions.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import * as THREE from 'three';
import { maxDiff } from './helpers';
import { arcball, quat, type Quat, type Vec2 } from '../../src/math';
import { messages } from '../../src/pages/arcball/messages';

const cursor = fc.tuple(
  fc.double({ min: -3, max: 3, noNaN: true }),
  fc.double({ min: -3, max: 3, noNaN: true }),
) as unknown as fc.Arbitrary<Vec2>;
/** The lecture's ProjectionArcBall, written out and normalized (three.js). */
const unit = (p: Vec2) => {
  const d = Math.hypot(p[0], p[1]);
  return new THREE.Vector3(p[0], p[1], d < Math.SQRT1_2 ? Math.sqrt(1 - d * d) : 1 / (2 * d)).normalize();
};
const asArray = (q: THREE.Quaternion): Quat => [q.x, q.y, q.z, q.w];
/** Twice the arc about û₁ × û₂, by three.js (null when the points are the same direction). */
const doubledByThree = (p1: Vec2, p2: Vec2): Quat | null => {
  const [u1, u2] = [unit(p1), unit(p2)];
  const axis = new THREE.Vector3().crossVectors(u1, u2);
  if (axis.length() < 1e-6) return null;
  return asArray(new THREE.Quaternion().setFromAxisAngle(axis.normalize(), 2 * u1.angleTo(u2)));
};
const angleOf = (q: Quat) => 2 * Math.atan2(Math.hypot(q[0], q[1], q[2]), q[3]); // in [0, 2π]: w < 0 past a half turn

describe('arcball.shoemake: q = û₂ û₁*, twice the arc', () => {
  it('is three.js’s rotation by 2·arccos(û₁ · û₂) about û₁ × û₂, sign included', () => {
    fc.assert(
      fc.property(cursor, cursor, (p1, p2) => {
        const own = doubledByThree(p1, p2);
        fc.pre(own !== null);
        expect(maxDiff(arcball.shoemake(p1, p2), own!)).toBeLessThan(1e-9);
      }),
      { numRuns: 2000 },
    );
  });
  it('is the product û₂ û₁* of the pure quaternions (three.js multiplies them)', () => {
    fc.assert(
      fc.property(cursor, cursor, (p1, p2) => {
        const [u1, u2] = [unit(p1), unit(p2)];
        const q = new THREE.Quaternion(u2.x, u2.y, u2.z, 0).multiply(new THREE.Quaternion(-u1.x, -u1.y, -u1.z, 0));
        expect(maxDiff(arcball.shoemake(p1, p2), asArray(q))).toBeLessThan(1e-12);
      }),
      { numRuns: 2000 },
    );
  });
  it('is unit, and turns by twice the angle of the lecture’s rotation, about its axis (shoemake = rotation²)', () => {
    fc.assert(
      fc.property(cursor, cursor, (p1, p2) => {
        const s = arcball.shoemake(p1, p2),
          r = arcball.rotation(p1, p2);
        expect(Math.abs(quat.norm(s) - 1)).toBeLessThan(1e-15);
        expect(Math.abs(angleOf(s) - 2 * angleOf(r))).toBeLessThan(1e-9);
        expect(maxDiff(s, quat.multiply(r, r))).toBeLessThan(1e-12);
      }),
      { numRuns: 2000 },
    );
  });
  it('telescopes: shoemake(p1, p2) shoemake(p0, p1) = shoemake(p0, p2), sign included', () => {
    fc.assert(
      fc.property(cursor, cursor, cursor, (p0, p1, p2) => {
        const composed = quat.multiply(arcball.shoemake(p1, p2), arcball.shoemake(p0, p1));
        expect(maxDiff(composed, arcball.shoemake(p0, p2))).toBeLessThan(1e-12);
      }),
      { numRuns: 2000 },
    );
  });
  it('carries û₁ past û₂ to the point 2θ along the arc: the turn’s image of û₁ is û₂ turned θ further', () => {
    fc.assert(
      fc.property(cursor, cursor, (p1, p2) => {
        const [u1, u2] = [unit(p1), unit(p2)];
        const s = arcball.shoemake(p1, p2);
        const image = u1.clone().applyQuaternion(new THREE.Quaternion(s[0], s[1], s[2], s[3]));
        const further = u2.clone().applyQuaternion(new THREE.Quaternion().setFromUnitVectors(u1, u2));
        expect(image.distanceTo(further)).toBeLessThan(1e-9);
      }),
      { numRuns: 1000 },
    );
  });
});

describe('arcball.shoemake: the singular cases, named', () => {
  it('the same point: exactly the identity, wherever it is', () => {
    for (const p of [
      [0, 0],
      [0.3, -0.2],
      [Math.SQRT1_2, 0],
      [1, 0],
      [-3, 3],
    ] as Vec2[])
      expect(arcball.shoemake(p, p)).toEqual([0, 0, 0, 1]);
  });
  it('opposite points cannot occur: every projected point has z > 0; on the sphere the arc stays under 90°, so w ≥ 0', () => {
    fc.assert(
      fc.property(cursor, (p) => {
        expect(arcball.project(p)[2]).toBeGreaterThan(0);
      }),
      { numRuns: 1000 },
    );
    // two opposite points at the seam 1/√2: û = (±½, 0, ½)·√2, 90° apart: a half turn, w = 0
    const seam = arcball.shoemake([-Math.SQRT1_2, 0], [Math.SQRT1_2, 0]);
    expect(Math.abs(seam[3])).toBeLessThan(1e-15);
    expect(Math.abs(Math.abs(seam[1]) - 1)).toBeLessThan(1e-15);
  });
  it('far on the hyperbola, opposite cursors: û₁ · û₂ < 0, w < 0, a turn past 180° (near 360°), continuous', () => {
    const far = arcball.shoemake([-3, 0], [3, 0]);
    expect(far[3]).toBeLessThan(-0.98);
    // û = (3, 0, 1/6)/‖…‖ is 3.18° above the screen: the arc is 173.6°, the turn 347.3°
    expect(angleOf(far) / (Math.PI / 180)).toBeCloseTo(360 - (4 * Math.atan(1 / 18)) / (Math.PI / 180), 9);
  });
});

describe('three.js ArcballControls beside Shoemake: the numbers the "Beyond the slide" card says', () => {
  /**
   * ArcballControls' turn of a drag (node_modules/three/examples/jsm/controls/ArcballControls.js): its orthographic
   * unprojectOnTbSurface, (x, y, √(r² − d²)) for d² ≤ r²/2 else (x, y, (r²/2)/d) — the lecture's surface for r = 1 —
   * and its onPointerMove's amount, max(distance / r, angle) × rotateSpeed (1), from the press's point.
   */
  const surface = (p: Vec2) => {
    const d2 = p[0] ** 2 + p[1] ** 2;
    return new THREE.Vector3(p[0], p[1], d2 <= 0.5 ? Math.sqrt(1 - d2) : 0.5 / Math.sqrt(d2));
  };
  const threeAmountDeg = (from: Vec2, to: Vec2) => {
    const [a, b] = [surface(from), surface(to)];
    return (Math.max(a.distanceTo(b), a.angleTo(b)) * 180) / Math.PI;
  };
  const shoemakeDeg = (from: Vec2, to: Vec2) => (angleOf(arcball.shoemake(from, to)) * 180) / Math.PI;
  it('on the sphere it turns by the angle, half Shoemake’s; (0, 0) → (2, 0): 122.4° against 165.7°; → (3, 0): 178.4° past 173.6°', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -0.7, max: 0.7, noNaN: true }),
        fc.double({ min: -0.7, max: 0.7, noNaN: true }),
        (x, y) => {
          const to: Vec2 = [x / 2, y / 2]; // within 1/√2 of the centre: on the sphere
          expect(threeAmountDeg([0, 0], to)).toBeCloseTo(shoemakeDeg([0, 0], to) / 2, 9);
        },
      ),
    );
    expect(threeAmountDeg([0, 0], [2, 0]).toFixed(1)).toBe('122.4');
    expect(shoemakeDeg([0, 0], [2, 0]).toFixed(1)).toBe('165.7');
    expect(threeAmountDeg([0, 0], [3, 0]).toFixed(1)).toBe('178.4');
    expect(shoemakeDeg([0, 0], [3, 0]).toFixed(1)).toBe('173.6');
    for (const lang of ['en', 'fr'] as const) {
      const said = messages[lang]['arcball.threeArcball'];
      for (const n of ['122.4', '165.7', '178.4', '173.6'])
        expect(said).toContain(lang === 'fr' ? n.replace('.', ',') : n);
      expect(said).toContain('enableAnimations');
    }
  });
});
