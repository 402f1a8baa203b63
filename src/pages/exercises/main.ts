import { startPage } from '../run';
import { meta } from './meta';
import { messages } from './messages';
import { derive, parse, serialize, type Derived, type State } from './state';
import { rootCard } from './root';
import { packagedChrome, showPackagedSheet } from './scorm';

showPackagedSheet(); // a SCORM package's page: its sheet at its seed, before the state is read from the URL

startPage<State, Derived>({
  meta,
  messages,
  parse,
  serialize,
  derive,
  angleUnits: false, // the exercises are in degrees, as the lecture's; their angle fields also take `rad`
  compactZoom: false, // no 3D view: the compact embed is the exercise card, reflowing to the host's width
  cards: (ctx) => ({ panels: [rootCard(ctx)] }),
});
packagedChrome(); // the site's frame around a package's sheet: its links to the site, no switch that reloads it
