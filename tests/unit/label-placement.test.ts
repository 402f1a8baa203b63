/** Where the view's labels go (issue 23, items 5, 6, 10): apart, off the obstacles, inside the view, and still when clear. */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { LABEL_GAP_PX, moved, placeLabels, tipBox, type Box } from '../../src/render/label-placement';

const BOUNDS: Box = { x: 0, y: 0, width: 480, height: 320 };

const meet = (a: Box, b: Box) =>
  a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
const inside = (a: Box, b: Box) =>
  a.x >= b.x - 1e-9 &&
  a.y >= b.y - 1e-9 &&
  a.x + a.width <= b.x + b.width + 1e-9 &&
  a.y + a.height <= b.y + b.height + 1e-9;

/** The labels where placeLabels puts them. */
function placed(labels: readonly Box[], obstacles: readonly Box[] = [], bounds = BOUNDS): Box[] {
  const offsets = placeLabels(labels, obstacles, bounds);
  return labels.map((box, i) => moved(box, offsets[i]!));
}

/** The pairs of boxes that meet: label with label, label with obstacle. */
function clashes(boxes: readonly Box[], obstacles: readonly Box[]): string[] {
  const out: string[] = [];
  boxes.forEach((a, i) => {
    boxes.slice(i + 1).forEach((b, j) => meet(a, b) && out.push(`label ${i} / label ${i + 1 + j}`));
    obstacles.forEach((b, j) => meet(a, b) && out.push(`label ${i} / obstacle ${j}`));
  });
  return out;
}

const label = (x: number, y: number, width = 120, height = 17): Box => ({ x, y, width, height });

describe('placeLabels', () => {
  test('two labels on the same spot are set apart, the first where it was asked', () => {
    const boxes = placed([label(100, 100), label(100, 100)]);
    expect(clashes(boxes, [])).toEqual([]);
    expect(boxes[0]).toEqual(label(100, 100));
    // moved as little as a label's height and the gap: above or below, not across the view
    expect(Math.abs(boxes[1]!.y - 100)).toBeLessThanOrEqual(17 + LABEL_GAP_PX + 8.5);
  });

  test("overlapping pairs (the axis-angle terms' two-line labels) are separated", () => {
    const terms = [
      label(130, 96, 210, 36),
      label(90, 130, 220, 36),
      label(200, 104, 230, 36),
      label(160, 120, 200, 17),
    ];
    expect(clashes(placed(terms), [])).toEqual([]);
  });

  test("a label is moved off an arrow's tip, an inset and the reset button", () => {
    const obstacles = [
      tipBox([160, 108]),
      { x: 290, y: 8, width: 188, height: 142 },
      { x: 380, y: 280, width: 92, height: 32 },
    ];
    const labels = [label(100, 100), label(250, 110), label(360, 285, 60, 17)];
    expect(clashes(placed(labels, obstacles), obstacles)).toEqual([]);
  });

  test('a label cut at the edge is brought inside the view, no further', () => {
    const [left, right, below] = placed([label(-30, 100), label(420, 40), label(200, 312)]);
    expect(left).toEqual(label(0, 100));
    expect(right).toEqual(label(360, 40));
    expect(below).toEqual(label(200, 303));
  });

  test('labels clear of everything stay where they are, exactly', () => {
    const labels = [label(10, 10), label(10, 40), label(300, 200, 40, 17)];
    expect(placeLabels(labels, [tipBox([200, 100])], BOUNDS)).toEqual([
      [0, 0],
      [0, 0],
      [0, 0],
    ]);
  });

  const box = (maxWidth: number) =>
    fc.record({
      x: fc.double({ min: 40, max: 440 - maxWidth, noNaN: true }),
      y: fc.double({ min: 60, max: 240, noNaN: true }),
      width: fc.double({ min: 10, max: maxWidth, noNaN: true }),
      height: fc.double({ min: 12, max: 20, noNaN: true }),
    });
  const tip = fc.tuple(fc.double({ min: 0, max: 480, noNaN: true }), fc.double({ min: 0, max: 320, noNaN: true }));

  test('any few labels among a few tips: inside the view, apart, off the tips, and the same every time', () => {
    fc.assert(
      fc.property(fc.array(box(120), { maxLength: 6 }), fc.array(tip, { maxLength: 6 }), (labels, tips) => {
        const obstacles = tips.map((t) => tipBox(t));
        const boxes = placed(labels, obstacles);
        expect(boxes.every((b) => inside(b, BOUNDS))).toBe(true);
        expect(clashes(boxes, obstacles)).toEqual([]);
        expect(placeLabels(labels, obstacles, BOUNDS)).toEqual(placeLabels(labels, obstacles, BOUNDS));
      }),
    );
  });

  test('whatever the crowd, every label stays inside the view (even one wider than it)', () => {
    fc.assert(
      fc.property(fc.array(box(380), { maxLength: 12 }), (labels) => {
        const wide = [...labels, label(-20, 150, 520, 17)];
        const bounds = { x: 0, y: 0, width: 480, height: 320 };
        placed(wide, [], bounds).forEach((b, i) => {
          expect(b.y >= 0 && b.y + b.height <= 320).toBe(true);
          expect(i === wide.length - 1 ? b.x === 0 : inside(b, bounds)).toBe(true);
        });
      }),
    );
  });
});
