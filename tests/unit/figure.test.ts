/** "Download figure": file names, where a point of the view lands in the image, the TeX snippet. */
import { describe, expect, test } from 'vitest';
import * as THREE from 'three';
import {
  exportFovDeg,
  figureFileName,
  figurePngName,
  labelScale,
  ndcToImage,
  texSnippet,
  FIGURE_BACKGROUNDS,
  wrappedLines,
} from '../../src/render/figure';
import { wrap } from '../../src/ui/figure';

describe('figureFileName', () => {
  test('after the page and its state', () => {
    expect(figureFileName('euler', new URLSearchParams('conv=XYZ&euler=0,90,0'), '1920x1080', 'png')).toBe(
      'euler_conv-XYZ_euler-0,90,0_1920x1080.png',
    );
  });
  test('only letters, digits, - _ , . and a bounded length', () => {
    const name = figureFileName(
      'camera',
      new URLSearchParams({ eye: '1/2 3', up: '<script>"', p: 'é'.repeat(300) }),
      '1280x720',
      'png',
    );
    expect(name).toMatch(/^[A-Za-z0-9,._-]+$/);
    expect(name.length).toBeLessThan(140);
    expect(name.endsWith('_1280x720.png')).toBe(true);
    expect(figureFileName('euler', new URLSearchParams(), 'formulas', 'tex')).toBe('euler_formulas.tex');
  });
  test('a PNG names its size and background: the transparent, white and dark ones never overwrite each other', () => {
    const params = new URLSearchParams('conv=XYZ&euler=0,90,0');
    const size = { width: 1920, height: 1080 };
    expect(figurePngName('euler', params, size, 'white', false)).toBe(
      'euler_conv-XYZ_euler-0,90,0_1920x1080_white.png',
    );
    expect(figurePngName('euler', params, size, 'dark', true)).toBe(
      'euler_conv-XYZ_euler-0,90,0_1920x1080_dark_formula.png',
    );
    const names = FIGURE_BACKGROUNDS.flatMap((b) =>
      [true, false].map((f) => figurePngName('euler', params, size, b, f)),
    );
    expect(new Set(names).size).toBe(6);
  });
});

/** The export camera as the viewport makes it: the view's camera with the image's aspect and a field fitted to it. */
function exportCamera(view: THREE.PerspectiveCamera, width: number, height: number): THREE.PerspectiveCamera {
  const shot = view.clone();
  shot.aspect = width / height;
  shot.fov = exportFovDeg(view.fov, view.aspect, shot.aspect);
  shot.updateProjectionMatrix();
  shot.updateMatrixWorld();
  return shot;
}

describe('label projection', () => {
  const view = new THREE.PerspectiveCamera(40, 4 / 3, 0.1, 100);
  view.position.set(3.2, 2.4, 4.2);
  const target = new THREE.Vector3(0.3, -0.2, 0.1);
  view.lookAt(target);
  view.updateMatrixWorld();
  const toImage = (p: THREE.Vector3, shot: THREE.PerspectiveCamera, w: number, hgt: number) => {
    const ndc = p.clone().project(shot);
    return ndcToImage([ndc.x, ndc.y], w, hgt);
  };
  /** The world point seen at the view's ndc (x, y), on the plane through the target. */
  const seenAt = (x: number, y: number) => {
    const depth = target.clone().project(view).z;
    return new THREE.Vector3(x, y, depth).unproject(view);
  };

  test.each([
    [1920, 1080],
    [1280, 720],
    [1080, 1080],
  ])('the view centre lands at the image centre (%i × %i)', (w, hgt) => {
    const [x, y] = toImage(target, exportCamera(view, w, hgt), w, hgt);
    expect(x).toBeCloseTo(w / 2, 6);
    expect(y).toBeCloseTo(hgt / 2, 6);
  });
  test("a wider image keeps the view's top and bottom edges", () => {
    const shot = exportCamera(view, 1920, 1080);
    expect(shot.fov).toBe(40);
    expect(toImage(seenAt(0, 1), shot, 1920, 1080)[1]).toBeCloseTo(0, 6);
    expect(toImage(seenAt(0, -1), shot, 1920, 1080)[1]).toBeCloseTo(1080, 6);
  });
  test("a square image keeps the view's left and right edges (what was in view stays in view)", () => {
    const shot = exportCamera(view, 1080, 1080);
    expect(shot.fov).toBeGreaterThan(40);
    expect(toImage(seenAt(-1, 0), shot, 1080, 1080)[0]).toBeCloseTo(0, 6);
    expect(toImage(seenAt(1, 0), shot, 1080, 1080)[0]).toBeCloseTo(1080, 6);
    const [, top] = toImage(seenAt(0, 1), shot, 1080, 1080);
    expect(top).toBeGreaterThan(0); // the top edge is inside, with room above
  });
  test('labels grow with the scene', () => {
    expect(labelScale(540, 40, 1080, 40)).toBeCloseTo(2, 12);
    expect(labelScale(600, 40, 1080, exportFovDeg(40, 4 / 3, 1))).toBeCloseTo(1080 / 600 / (4 / 3), 12);
  });
  test('ndc corners to image corners, y down', () => {
    expect(ndcToImage([-1, 1], 1280, 720)).toEqual([0, 0]);
    expect(ndcToImage([1, -1], 1280, 720)).toEqual([1280, 720]);
  });
});

describe('texSnippet', () => {
  const text = texSnippet(
    'Euler angles & gimbal lock — Rotations in 3D',
    'https://example.org/euler/?conv=XYZ&euler=0,90,0&lang=en',
    [
      {
        name: 'The lecture’s example, in your convention',
        tex: 'R_x(\\alpha)\\,R_y(90^\\circ) = \\begin{pmatrix}0&1\\\\1&0\\end{pmatrix}',
      },
      { name: 'Cam\nand View', tex: '\\textcolor{#b2186b}{0{,}5}' },
    ],
  );
  test('a comment naming each formula, then \\[ … \\]', () => {
    const lines = text.split('\n');
    expect(lines[0]).toBe('% Euler angles & gimbal lock — Rotations in 3D');
    expect(lines[1]).toBe('% https://example.org/euler/?conv=XYZ&euler=0,90,0&lang=en');
    expect(lines[2]).toBe('% \\usepackage{amsmath} \\usepackage{xcolor}');
    expect(lines).toContain('% The lecture’s example, in your convention');
    expect(lines).toContain('\\[ R_x(\\alpha)\\,R_y(90^\\circ) = \\begin{pmatrix}0&1\\\\1&0\\end{pmatrix} \\]');
    expect(lines).toContain('% Cam and View'); // a name never breaks out of its comment
  });
  test("KaTeX's #hex colours as xcolor writes them", () => {
    expect(text).toContain('\\[ \\textcolor[HTML]{b2186b}{0{,}5} \\]');
  });
  test('no xcolor when no colour is used', () => {
    expect(texSnippet('t', 'u', [{ name: 'a', tex: 'x' }])).not.toContain('xcolor');
  });
});

test('wrap: words in lines no wider than the room', () => {
  const measure = (s: string) => s.length * 10;
  expect(wrap('The lecture’s example, in your convention', 200, measure)).toEqual([
    'The lecture’s',
    'example, in your',
    'convention',
  ]);
  expect(wrap('unbreakablewordthatislong', 50, measure)).toEqual(['unbreakablewordthatislong']);
});

describe('texToSvg (MathJax, the SVG download)', () => {
  test('the KaTeX macros the pages use typeset, as paths', async () => {
    const { texToSvg } = await import('../../src/ui/figure-svg');
    for (const tex of [
      '\\begin{pmatrix}1&0\\\\0&1\\end{pmatrix}',
      '\\begin{aligned}a&=b\\\\&=c\\end{aligned}',
      '\\operatorname{atan2}(y, x)',
      '\\bm{n}\\cdot\\mathbf{v}',
      '\\textcolor{#b2186b}{0{,}5}',
      '\\color{#00697a}x',
      '\\textsf{R}\\,\\textit{v}\\,n^{\\mathsf T}\\mathtt{M}',
      '\\tfrac12\\lVert v\\rVert',
      '\\left(\\begin{array}{c|c}R&t\\\\\\hline 0&1\\end{array}\\right)',
    ]) {
      const { svg, error } = texToSvg(tex);
      expect(error, tex).toBeNull();
      expect(svg).toMatch(/^<\?xml[^>]*>\n<svg [^>]*xmlns="http:\/\/www.w3.org\/2000\/svg"/);
      expect(svg).toContain('<path');
      // well-formed XML: no attribute declared twice on the root (the xlink namespace was)
      const root = /<svg [^>]*>/.exec(svg)![0];
      const names = [...root.matchAll(/\s([\w:-]+)=/g)].map((m) => m[1]);
      expect(new Set(names).size, root).toBe(names.length);
    }
  });
  test('an unknown macro is reported, not drawn silently', async () => {
    const { texToSvg } = await import('../../src/ui/figure-svg');
    expect(texToSvg('\\nosuchmacro x').error).not.toBeNull();
  });
});

describe('wrappedLines (an inset caption in a figure)', () => {
  // a font where every character is 10 px wide at scale 1
  const g = {
    font: '',
    measureText: (text: string) => ({ width: 10 * text.length }),
  } as unknown as CanvasRenderingContext2D;
  const style = {
    font: { style: 'normal', weight: '700', sizePx: 14, family: 'sans-serif' },
    color: '#000',
    background: null,
    paddingPx: [0, 0],
    radiusPx: 0,
    align: 'left',
  } as const;
  test('words fill each line up to the width, as the browser wraps them', () => {
    expect(wrappedLines(g, 'What the camera sees (View)', style, 1, 150)).toEqual(['What the camera', 'sees (View)']);
    expect(wrappedLines(g, 'What the camera sees (View)', style, 1, 270)).toEqual(['What the camera sees (View)']);
  });
  test('a word wider than the line keeps a line of its own; spaces collapse', () => {
    expect(wrappedLines(g, '  a   extraordinarily b ', style, 1, 50)).toEqual(['a', 'extraordinarily', 'b']);
  });
});
