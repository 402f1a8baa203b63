import { startPage } from '../run';
import { meta } from './meta';
import { messages } from './messages';
import { derive, parse, serialize, type Derived, type State } from './state';
import { postMessageApi, slideMap } from './view';
import { embedBuilder } from './controls';
import { contentsCard } from './contents';

startPage<State, Derived>({
  meta,
  messages,
  parse,
  serialize,
  derive,
  compactZoom: false, // no 3D view of its own
  cards(ctx) {
    document.body.classList.add('lecturer-page');
    const builder = embedBuilder(ctx); // built first: its fields' ids come before the other sections'
    return {
      panels: [contentsCard(ctx), { id: 'slides', el: slideMap(ctx) }, builder, { id: 'api', el: postMessageApi(ctx) }],
    };
  },
});
