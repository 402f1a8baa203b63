/**
 * Meshes as data (vertices, normals, triangles), for pages that compute on a mesh's vertices (its
 * barycenter, its normals under M) and draw that same mesh: one source for the numbers and the picture.
 */
import * as THREE from 'three';
import { TeapotGeometry } from 'three/examples/jsm/geometries/TeapotGeometry.js';
import type { Vec3 } from '../math';

export const MESH_IDS = ['sphere', 'torus', 'cube', 'teapot'] as const;
export type MeshId = (typeof MESH_IDS)[number];

export interface MeshData {
  readonly id: MeshId;
  /**
   * The vertices, each once (the copies a generator makes along a seam are merged): the pᵢ of "a
   * mesh with vertices (pᵢ), i ∈ [1, N]". A cube keeps three vertices per corner, one per face, so
   * that its faces stay flat.
   */
  readonly positions: readonly Vec3[];
  /** The unit normal at each vertex. */
  readonly normals: readonly Vec3[];
  /** Triangles as vertex indices, counter-clockwise seen from outside (three.js's front faces). */
  readonly triangles: readonly (readonly [number, number, number])[];
}

/**
 * Every mesh fits in a ball of this radius about the origin (the teapot's body is centred, its spout and handle are
 * not).
 */
const RADIUS = 1;

function generator(id: MeshId): THREE.BufferGeometry {
  switch (id) {
    case 'sphere':
      return new THREE.SphereGeometry(1, 48, 24);
    case 'torus':
      return new THREE.TorusGeometry(0.68, 0.3, 24, 64);
    case 'cube':
      return new THREE.BoxGeometry(1.1, 1.1, 1.1);
    case 'teapot':
      return new TeapotGeometry(1, 6);
  }
}

function readData(id: MeshId): MeshData {
  const geometry = generator(id);
  const position = geometry.getAttribute('position');
  const normal = geometry.getAttribute('normal');
  const index = geometry.getIndex();
  let scale = 0;
  for (let i = 0; i < position.count; i++)
    scale = Math.max(scale, Math.hypot(position.getX(i), position.getY(i), position.getZ(i)));
  scale = RADIUS / scale;
  // Copies of one position are merged (a cube's are not: its faces stay flat) and their generator
  // normals averaged: those are the surface's own, outwards, which recomputing from the triangles
  // would not be (the teapot's patches do not all wind alike).
  const at = new Map<string, number>();
  const positions: Vec3[] = [];
  const sums: Vec3[] = [];
  const merged: number[] = [];
  for (let i = 0; i < position.count; i++) {
    const p: Vec3 = [position.getX(i) * scale, position.getY(i) * scale, position.getZ(i) * scale];
    const key = id === 'cube' ? String(i) : p.map((x) => Math.round(x * 1e6)).join(',');
    let k = at.get(key);
    if (k === undefined) {
      at.set(key, (k = positions.length));
      positions.push(p);
      sums.push([0, 0, 0]);
    }
    const sum = sums[k]!;
    sums[k] = [sum[0] + normal.getX(i), sum[1] + normal.getY(i), sum[2] + normal.getZ(i)];
    merged.push(k);
  }
  const normals = sums.map((n): Vec3 => {
    const length = Math.hypot(...n);
    return [n[0] / length, n[1] / length, n[2] / length];
  });
  const triangles: [number, number, number][] = [];
  const count = index ? index.count : position.count;
  for (let i = 0; i < count; i += 3) {
    const [a, b, c] = [0, 1, 2].map((j) => merged[index ? index.getX(i + j) : i + j]!) as [number, number, number];
    if (a !== b && b !== c && c !== a) triangles.push([a, b, c]); // a cusp's triangles collapse once merged
  }
  geometry.dispose();
  return { id, positions, normals, triangles };
}

const cache = new Map<MeshId, MeshData>();

/** The mesh's data, computed once per page. */
export function meshData(id: MeshId): MeshData {
  let data = cache.get(id);
  if (!data) cache.set(id, (data = readData(id)));
  return data;
}

/** A geometry of the mesh (position and normal, indexed) for three.js to draw. */
export function meshGeometry(data: MeshData): THREE.BufferGeometry {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(data.positions.flat(), 3));
  geometry.setAttribute('normal', new THREE.Float32BufferAttribute(data.normals.flat(), 3));
  geometry.setIndex(data.triangles.flat());
  return geometry;
}
