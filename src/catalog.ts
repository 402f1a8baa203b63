/**
 * The site's page registry: every `src/pages/<id>/meta.ts`, found by this one glob, and what follows
 * from them (src/registry.ts): the gallery's groups, the lecture's order, the ids. Nothing else lists pages.
 */
import type { PageMeta } from './ui/page';
import { metasOf, pageRegistry, type RegisteredMeta } from './registry';

export const registry = pageRegistry(
  metasOf(import.meta.glob<{ meta: RegisteredMeta }>('./pages/*/meta.ts', { eager: true })),
);

/** Every lecture page's meta, in the lecture's order. */
export function catalog(): PageMeta[] {
  return [...registry.lecture];
}

/** The pages just before and after `id` in the lecture's order. */
export function lectureNeighbours(id: string): { previous: PageMeta | null; next: PageMeta | null } {
  return registry.neighbours(id);
}
