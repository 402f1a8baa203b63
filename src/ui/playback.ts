/**
 * Plays a parameter from where it is to 1: smoothly, one value per frame, or, when the reader asked
 * for reduced motion, in four still steps a little apart (the same places, without the movement).
 */
export interface Playback {
  readonly playing: boolean;
  /** From `from` (0 when already at the end) to 1; calls onValue for each value shown. */
  start(from: number): void;
  stop(): void;
}

export const REDUCED_STEP = 0.25;

export function playback(o: {
  durationMs: number;
  onValue: (t: number) => void;
  onPlaying: (playing: boolean) => void;
}): Playback {
  let timer: number | null = null;
  let frame: number | null = null;
  const reduced = () => window.matchMedia('(prefers-reduced-motion: reduce)').matches;
  const stop = () => {
    if (frame !== null) cancelAnimationFrame(frame);
    if (timer !== null) clearTimeout(timer);
    const was = frame !== null || timer !== null;
    frame = timer = null;
    if (was) o.onPlaying(false);
  };
  return {
    get playing() {
      return frame !== null || timer !== null;
    },
    stop,
    start(from) {
      stop();
      const t0 = from >= 1 ? 0 : from;
      o.onPlaying(true);
      if (reduced()) {
        const step = (t: number) => {
          o.onValue(t);
          if (t >= 1) return stop();
          timer = window.setTimeout(
            () => step(Math.min(1, (Math.floor(t / REDUCED_STEP + 1e-9) + 1) * REDUCED_STEP)),
            o.durationMs / 4,
          );
        };
        step(t0);
        return;
      }
      const startMs = performance.now();
      const tick = (now: number) => {
        const t = Math.min(1, t0 + ((now - startMs) / o.durationMs) * (1 - t0));
        o.onValue(t);
        if (t >= 1) return stop();
        frame = requestAnimationFrame(tick);
      };
      frame = requestAnimationFrame(tick);
    },
  };
}
