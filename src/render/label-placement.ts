/**
 * Where a view's labels go (issue 23, items 5, 6 and 10): each keeps its anchor, the point it names,
 * and is moved only when its box there would cover another label, an arrow's tip, an inset or a button,
 * or be cut at the view's edge: to the nearest free spot among offsets around the anchor, inside the
 * view. Boxes in, offsets out (no DOM, no three.js): the screen (viewport.ts) and the PNG export
 * place their labels with the same function, so the figure matches the view.
 */

/** A rectangle: x, y its top-left corner, in the view's (or the image's) pixels, y down. */
export interface Box {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

export type Offset = readonly [number, number];

/** The air kept between two labels, and between a label and what it must not cover. */
export const LABEL_GAP_PX = 2;
/** Half the side of the square an arrow's tip keeps free. */
export const TIP_HALF_PX = 5;
/** Candidate offsets: this many steps each way, across and up or down. */
const STEPS = 12;

export const moved = (box: Box, [dx, dy]: Offset): Box => ({ ...box, x: box.x + dx, y: box.y + dy });

/** The square an arrow's tip keeps free of labels. */
export const tipBox = ([x, y]: readonly [number, number], half = TIP_HALF_PX): Box => ({
  x: x - half,
  y: y - half,
  width: 2 * half,
  height: 2 * half,
});

/** The area a box at x, y of this size (grown by the gap) shares with `b`. */
function overlapAt(x: number, y: number, width: number, height: number, b: Box): number {
  const w = Math.min(x + width + LABEL_GAP_PX, b.x + b.width) - Math.max(x - LABEL_GAP_PX, b.x);
  const h = Math.min(y + height + LABEL_GAP_PX, b.y + b.height) - Math.max(y - LABEL_GAP_PX, b.y);
  return w > 0 && h > 0 ? w * h : 0;
}
const overlap = (a: Box, b: Box) => overlapAt(a.x, a.y, a.width, a.height, b);

/** The offset that brings `box` moved by `offset` inside `bounds` (its top-left corner first when it is larger). */
function clamped(box: Box, [dx, dy]: Offset, bounds: Box): Offset {
  const inside = (at: number, size: number, lo: number, span: number) => Math.max(lo, Math.min(at, lo + span - size));
  return [
    inside(box.x + dx, box.width, bounds.x, bounds.width) - box.x,
    inside(box.y + dy, box.height, bounds.y, bounds.height) - box.y,
  ];
}

/** The candidate offsets by label size: a label keeps its size from frame to frame, so they are sorted once. */
const candidatesBySize = new Map<string, readonly Offset[]>();
const CACHED_SIZES = 64;

/**
 * The offsets tried for a label of this size, nearest first: a grid of half its height up and down,
 * and across in steps that grow with its width (a long label moves sideways by less of itself).
 */
function candidates(box: Box): readonly Offset[] {
  const key = `${box.width}x${box.height}`;
  const known = candidatesBySize.get(key);
  if (known) return known;
  const stepY = box.height / 2;
  const stepX = Math.max(box.height / 2, box.width / STEPS);
  const offsets: Offset[] = [];
  for (let i = -STEPS; i <= STEPS; i++) for (let j = -STEPS; j <= STEPS; j++) offsets.push([i * stepX, j * stepY]);
  // nearest first; at equal distances, the order of the grid (left to right, top to bottom): deterministic
  const sorted = offsets
    .map((o, k) => ({ o, k, d: Math.hypot(o[0], o[1]) }))
    .sort((a, b) => a.d - b.d || a.k - b.k)
    .map(({ o }) => o);
  if (candidatesBySize.size >= CACHED_SIZES) candidatesBySize.clear();
  candidatesBySize.set(key, sorted);
  return sorted;
}

/** The area `box` moved by dx, dy shares with the others, counted until it reaches `enough` (no better). */
function cost(box: Box, [dx, dy]: Offset, others: readonly Box[], enough = Infinity): number {
  let sum = 0;
  for (const other of others) {
    sum += overlapAt(box.x + dx, box.y + dy, box.width, box.height, other);
    if (sum >= enough) break;
  }
  return sum;
}

/** The first free offset nearest the anchor, else the one that covers least. */
function bestOffset(box: Box, taken: readonly Box[], bounds: Box): Offset {
  let best: Offset = clamped(box, [0, 0], bounds);
  let least = Infinity;
  for (const candidate of candidates(box)) {
    const offset = clamped(box, candidate, bounds);
    const c = cost(box, offset, taken, least);
    if (c < least) [best, least] = [offset, c];
    if (c === 0) break;
  }
  return best;
}

/**
 * Each label's offset from its anchored box. The labels already clear of everything (the obstacles
 * and the other labels where they are) stay; the others, in their order, take the nearest free spot
 * left. Deterministic, and every offset keeps its label inside `bounds`.
 */
export function placeLabels(labels: readonly Box[], obstacles: readonly Box[], bounds: Box): Offset[] {
  const inBounds = labels.map((box) => moved(box, clamped(box, [0, 0], bounds)));
  const clear = inBounds.map(
    (box, i) =>
      cost(box, [0, 0], obstacles) === 0 && inBounds.every((other, j) => j === i || overlap(box, other) === 0),
  );
  const taken: Box[] = [...obstacles, ...inBounds.filter((_, i) => clear[i])];
  return labels.map((box, i) => {
    if (clear[i]) return clamped(box, [0, 0], bounds);
    const offset = bestOffset(box, taken, bounds);
    taken.push(moved(box, offset));
    return offset;
  });
}
