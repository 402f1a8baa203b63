/**
 * The gallery's list: every page of DESIGN.md in the lecture's order. A built page brings its own
 * meta.ts (found by the glob); the others are shown as coming, with their planned goal.
 */
import type { PageMeta } from './ui/page';
import type { MessageKey } from './i18n';

const built = import.meta.glob<{ meta: PageMeta }>('./pages/*/meta.ts', { eager: true });

const PLANNED: readonly PageMeta[] = [
  { id: 'exercises', title: 'exercises.title', goal: 'exercises.goal', section: 'exercises.section' },
];
/** The lecture's parts, in its order: the gallery's groups, and the order of the pages' previous/next links. */
export const PARTS: readonly { readonly title: MessageKey; readonly ids: readonly string[] }[] = [
  { title: 'part.rotations', ids: ['representations', 'euler', 'axis-angle', 'quaternions'] },
  { title: 'part.interpolation', ids: ['interpolation', 'affine'] },
  { title: 'part.transforms', ids: ['transforms', 'camera', 'arcball', 'normals'] },
  { title: 'part.exercises', ids: ['exercises'] },
];
const ORDER = PARTS.flatMap((part) => part.ids);

export interface CatalogEntry {
  readonly meta: PageMeta;
  readonly built: boolean;
}

export function catalog(): CatalogEntry[] {
  const builtMetas = Object.values(built).map((m) => m.meta);
  const entries = [
    ...builtMetas.map((meta) => ({ meta, built: true })),
    ...PLANNED.filter((p) => !builtMetas.some((b) => b.id === p.id)).map((meta) => ({ meta, built: false })),
  ];
  return entries.sort((a, b) => ORDER.indexOf(a.meta.id) - ORDER.indexOf(b.meta.id));
}

/** The built pages just before and after `id` in the lecture's order (a page not built yet is skipped). */
export function lectureNeighbours(id: string): { previous: PageMeta | null; next: PageMeta | null } {
  const pages = catalog().filter((entry) => entry.built).map((entry) => entry.meta);
  const at = pages.findIndex((meta) => meta.id === id);
  return { previous: at > 0 ? pages[at - 1]! : null, next: at >= 0 && at < pages.length - 1 ? pages[at + 1]! : null };
}
