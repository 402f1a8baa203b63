import { describe, expect, it } from 'vitest';
import { fitDistance, homeDistance, isSoftwareRenderer } from '../../src/render/viewport';

const FOV_HALF = (20 * Math.PI) / 180;

/** Where a point lands on screen, in pixels from the centre, for a camera at `distance` along `d` looking at the origin. */
function project(
  p: readonly number[],
  d: readonly [number, number, number],
  distance: number,
  widthPx: number,
  heightPx: number,
) {
  const rl = Math.hypot(d[2], d[0]);
  const right = [d[2] / rl, 0, -d[0] / rl];
  const up = [
    d[1] * right[2]! - d[2] * right[1]!,
    d[2] * right[0]! - d[0] * right[2]!,
    d[0] * right[1]! - d[1] * right[0]!,
  ];
  const dot = (a: readonly number[], b: readonly number[]) => a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!;
  const depth = distance - dot(p, d);
  const tanV = Math.tan(FOV_HALF);
  return {
    x: (dot(p, right) / depth / (tanV * (widthPx / heightPx))) * (widthPx / 2),
    y: (dot(p, up) / depth / tanV) * (heightPx / 2),
  };
}

describe('the home view frames every label', () => {
  const d: [number, number, number] = [
    3.2 / Math.hypot(3.2, 2.4, 4.2),
    2.4 / Math.hypot(3.2, 2.4, 4.2),
    4.2 / Math.hypot(3.2, 2.4, 4.2),
  ];

  it('is never nearer than the scene’s radius needs', () => {
    expect(fitDistance([], 2, d, 800, 600, 22)).toBeCloseTo(homeDistance(2, 800 / 600), 12);
  });

  it('moves back until the world y label (above the scene’s sphere) is 22 px inside the top edge', () => {
    const label = [0, 2.35, 0] as const;
    for (const [w, h] of [
      [800, 600],
      [493, 370],
      [360, 270],
      [1200, 500],
    ] as const) {
      const distance = fitDistance([label], 2, d, w, h, 22);
      expect(distance).toBeGreaterThan(homeDistance(2, w / h));
      const at = project(label, d, distance, w, h);
      expect(Math.max(Math.abs(at.x) - (w / 2 - 22), Math.abs(at.y) - (h / 2 - 22))).toBeCloseTo(0, 6); // on the margin, not beyond
    }
  });

  it('every label of a set is inside the margin, one exactly on it', () => {
    const labels = [
      [2.35, 0, 0],
      [0, 2.35, 0],
      [0, 0, 2.35],
      [-1.2, 1.9, -0.4],
    ] as const;
    const distance = fitDistance(labels, 1.5, d, 640, 480, 22);
    const worst = Math.max(
      ...labels.map((p) => {
        const at = project(p, d, distance, 640, 480);
        return Math.max(Math.abs(at.x) - (320 - 22), Math.abs(at.y) - (240 - 22));
      }),
    );
    expect(worst).toBeCloseTo(0, 6);
  });
});

describe('a software renderer is known by its name (no multisampling there)', () => {
  it.each([
    'ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero) (0x0000C0DE)), SwiftShader driver)',
    'llvmpipe (LLVM 15.0.6, 256 bits)',
    'Mesa OffScreen softpipe',
    'ANGLE (Microsoft, Microsoft Basic Render Driver Direct3D11 vs_5_0 ps_5_0)',
  ])('software: %s', (name) => expect(isSoftwareRenderer(name)).toBe(true));
  it.each([
    'ANGLE (Intel, Intel(R) UHD Graphics 620 Direct3D11 vs_5_0 ps_5_0, D3D11)',
    'Apple M1',
    'ANGLE (NVIDIA, NVIDIA GeForce RTX 3060 (0x00002503) Direct3D11 vs_5_0 ps_5_0, D3D11)',
    'Mesa Intel(R) Xe Graphics (TGL GT2)',
    'AMD Radeon Pro 5500M OpenGL Engine',
    'WebKit WebGL',
    '',
  ])('a GPU, or not said: %s', (name) => expect(isSoftwareRenderer(name)).toBe(false));
});
