/** What the Euler and representations pages' claims tests share: their CLAIMS table's check, and this test code's own Euler rotation (three.js). */
import { expect } from 'vitest';
import * as THREE from 'three';
import type { Claim } from '../../src/ui/claims';
import type { PageCatalog } from '../../src/i18n';

/** Every sentence a CLAIMS table names exists in both languages, and each claim states its tolerance. */
export function expectClaimsListed(table: readonly Claim[], messages: PageCatalog): void {
  for (const claim of table) {
    expect(claim.tolerance.length).toBeGreaterThan(3);
    for (const key of claim.messages) {
      expect(messages.en![key], key).toBeTruthy();
      expect(messages.fr![key], key).toBeTruthy();
    }
  }
}

const DEG = Math.PI / 180;
export const AXIS = {
  x: new THREE.Vector3(1, 0, 0),
  y: new THREE.Vector3(0, 1, 0),
  z: new THREE.Vector3(0, 0, 1),
} as const;
export const letters = (c: string) => [...c.toLowerCase()] as ('x' | 'y' | 'z')[];
export const isIntrinsic = (c: string) => c === c.toUpperCase();

/** The rotation of the angles (degrees), as three.js quaternions multiplied in the convention's order. */
export function rotation(c: string, anglesDeg: readonly number[]): THREE.Quaternion {
  const [q0, q1, q2] = letters(c).map((l, i) => new THREE.Quaternion().setFromAxisAngle(AXIS[l], anglesDeg[i]! * DEG));
  return isIntrinsic(c) ? q0!.multiply(q1!).multiply(q2!) : q2!.multiply(q1!).multiply(q0!);
}

/** How far apart two rotations are: ‖a ∓ b‖ (q ≡ −q), about half the angle between them, without acos's loss near 1. */
export function apart(a: THREE.Quaternion, b: THREE.Quaternion): number {
  const d = (s: number) => Math.hypot(a.x - s * b.x, a.y - s * b.y, a.z - s * b.z, a.w - s * b.w);
  return Math.min(d(1), d(-1));
}
