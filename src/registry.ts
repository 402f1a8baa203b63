/**
 * The page registry: every page of the site, from its own meta.ts, and all that follows from them —
 * the gallery's groups, the lecture's order (previous/next), the ids the slide map links to, the
 * lecture sections that need a title. Pure: it takes the metas as an argument; the one glob that finds
 * them is in src/catalog.ts (the edge), so that a test can build a registry from an in-memory list.
 */
import type { MessageKey } from './i18n';
import type { PageMeta } from './ui/page';

/** A lecture page's place in the lecture. */
export interface LecturePlace {
  /** The lecture's part it belongs to (the gallery's group), by its title's key, e.g. 'part.rotations'. */
  readonly part: MessageKey;
  /**
   * Its place in the lecture's order (the previous/next links, the slide map): unique; the pages of a part
   * are consecutive, and the parts come in the order of their first page.
   */
  readonly step: number;
}

/** What a page's meta.ts declares: the page (its id is its folder and its URL) and its place in the lecture. */
export interface RegisteredMeta extends PageMeta {
  /** Absent on a page that is registered but no step of the lecture (the lecturer's page). */
  readonly lecture?: LecturePlace;
}

/** A part of the lecture: the gallery's group. */
export interface Part {
  readonly title: MessageKey;
  /** Its pages, in the lecture's order. */
  readonly pages: readonly RegisteredMeta[];
}

export interface Registry {
  /** Every registered page: the lecture's in its order, then the others by id. */
  readonly pages: readonly RegisteredMeta[];
  readonly ids: readonly string[];
  /** The lecture's pages in its order: the previous/next links, the ids the slide map links to. */
  readonly lecture: readonly RegisteredMeta[];
  readonly lectureIds: readonly string[];
  /** The gallery's groups, in the lecture's order. */
  readonly parts: readonly Part[];
  /** The lecture pages' section keys, in order: each has its title in src/i18n/sections.ts. */
  readonly sections: readonly MessageKey[];
  page(id: string): RegisteredMeta | undefined;
  /** The lecture pages just before and after `id` (none for a page that is no step of the lecture). */
  neighbours(id: string): { previous: RegisteredMeta | null; next: RegisteredMeta | null };
  /**
   * Checks a list kept per page elsewhere (a test's entries, the bench's measures) against the registry:
   * the registered pages it leaves out with no reason in `exempt`, and the ids it (or `exempt`) names that
   * are no registered page.
   */
  unlisted(
    listed: Iterable<string>,
    exempt?: Readonly<Record<string, string>>,
  ): { missing: string[]; unknown: string[] };
}

const ID = /^[a-z][a-z0-9]*(-[a-z0-9]+)*$/;

function check(metas: readonly RegisteredMeta[], lecture: readonly RegisteredMeta[]): void {
  const seen = new Set<string>();
  for (const { id } of metas) {
    if (!ID.test(id)) throw new Error(`page registry: the id “${id}” is not a kebab-case folder name`);
    if (seen.has(id)) throw new Error(`page registry: two pages have the id “${id}”`);
    seen.add(id);
  }
  lecture.forEach((meta, i) => {
    const { step, part } = meta.lecture!;
    if (!Number.isFinite(step)) throw new Error(`page registry: ${meta.id}'s step is not a number`);
    const before = lecture[i - 1]?.lecture;
    if (before?.step === step)
      throw new Error(`page registry: ${lecture[i - 1]!.id} and ${meta.id} share step ${step}`);
    if (before && before.part !== part && lecture.slice(0, i).some((m) => m.lecture!.part === part))
      throw new Error(`page registry: the pages of ${part} are not consecutive in the lecture (${meta.id})`);
  });
}

/** The registry of these pages; throws on two pages with one id or one step, or a part split by another. */
export function pageRegistry(metas: Iterable<RegisteredMeta>): Registry {
  const all = [...metas];
  const lecture = all.filter((m) => m.lecture).sort((a, b) => a.lecture!.step - b.lecture!.step);
  check(all, lecture);
  const others = all.filter((m) => !m.lecture).sort((a, b) => (a.id < b.id ? -1 : a.id > b.id ? 1 : 0));
  const pages = [...lecture, ...others];
  const parts: Part[] = [];
  for (const meta of lecture) {
    const last = parts[parts.length - 1];
    if (last?.title === meta.lecture!.part) (last.pages as RegisteredMeta[]).push(meta);
    else parts.push({ title: meta.lecture!.part, pages: [meta] });
  }
  const ids = pages.map((m) => m.id);
  return {
    pages,
    ids,
    lecture,
    lectureIds: lecture.map((m) => m.id),
    parts,
    sections: lecture.map((m) => m.section),
    page: (id) => pages.find((m) => m.id === id),
    neighbours(id) {
      const at = lecture.findIndex((m) => m.id === id);
      return { previous: at > 0 ? lecture[at - 1]! : null, next: at >= 0 ? (lecture[at + 1] ?? null) : null };
    },
    unlisted(listed, exempt = {}) {
      const named = new Set([...listed, ...Object.keys(exempt)]);
      return { missing: ids.filter((id) => !named.has(id)), unknown: [...named].filter((id) => !ids.includes(id)) };
    },
  };
}

/**
 * The metas of a glob of `./pages/<folder>/meta.ts` modules (what `import.meta.glob` gives), each checked
 * to carry its folder's name as its id: the id is the page's URL, and the folder is what Vite builds.
 */
export function metasOf(modules: Readonly<Record<string, { readonly meta: RegisteredMeta }>>): RegisteredMeta[] {
  return Object.entries(modules).map(([path, { meta }]) => {
    const folder = /([^/]+)\/meta\.ts$/.exec(path)?.[1];
    if (folder !== meta.id)
      throw new Error(`page registry: ${path} declares the id “${meta.id}”, not its folder's name`);
    return meta;
  });
}
