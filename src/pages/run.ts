/**
 * How a page's main.ts starts it: runPage (src/ui/page.ts) with what the framework must not import
 * itself, the lecture's order from the catalog (ui never imports pages or the catalog).
 */
import { lectureNeighbours } from '../catalog';
import { runPage, type PageDefinition } from '../ui/page';

export function startPage<S, D>(definition: PageDefinition<S, D>): void {
  runPage(definition, { neighbours: lectureNeighbours(definition.meta.id) });
}
