import { describe, expect, it } from 'vitest';
import { MESH_IDS, meshData, meshGeometry } from '../../src/render/meshes';
import { vec3 } from '../../src/math';

describe('meshes as data', () => {
  it.each(MESH_IDS)('%s: unit normals, in the unit ball, every triangle counter-clockwise seen from outside', (id) => {
    const d = meshData(id);
    expect(d.normals).toHaveLength(d.positions.length);
    for (const n of d.normals) expect(vec3.length(n)).toBeCloseTo(1, 12);
    expect(Math.max(...d.positions.map((p) => vec3.length(p)))).toBeCloseTo(1, 12);
    for (const [a, b, c] of d.triangles) {
      const P = d.positions;
      const face = vec3.cross(vec3.sub(P[b]!, P[a]!), vec3.sub(P[c]!, P[a]!));
      expect(vec3.length(face)).toBeGreaterThan(0);
      expect(vec3.dot(face, vec3.add(vec3.add(d.normals[a]!, d.normals[b]!), d.normals[c]!))).toBeGreaterThan(0);
    }
  });

  it('a seam is merged: the sphere has 48 × 23 + 2 vertices, each normal is its position', () => {
    const d = meshData('sphere');
    expect(d.positions).toHaveLength(48 * 23 + 2);
    d.positions.forEach((p, i) => expect(vec3.length(vec3.sub(p, d.normals[i]!))).toBeLessThan(1e-6));
  });

  it('a cube keeps its faces flat: 24 vertices, normals along the axes', () => {
    const d = meshData('cube');
    expect(d.positions).toHaveLength(24);
    for (const n of d.normals) expect(n.filter((x) => Math.abs(x) === 1)).toHaveLength(1);
  });

  it('the teapot is asymmetric: its vertices\u2019 barycenter is not its bounding box\u2019s centre', () => {
    const { positions } = meshData('teapot');
    const mean = vec3.scale(
      positions.reduce((s, p) => vec3.add(s, p), [0, 0, 0]),
      1 / positions.length,
    );
    const centre = [0, 1, 2].map(
      (i) => (Math.min(...positions.map((p) => p[i]!)) + Math.max(...positions.map((p) => p[i]!))) / 2,
    ) as [number, number, number];
    expect(vec3.length(vec3.sub(mean, centre))).toBeGreaterThan(0.05);
  });

  it('the geometry draws the same vertices and triangles', () => {
    const d = meshData('torus');
    const g = meshGeometry(d);
    expect(g.getAttribute('position').count).toBe(d.positions.length);
    expect(g.getIndex()!.count).toBe(3 * d.triangles.length);
    expect(meshData('torus')).toBe(d); // computed once
  });
});
