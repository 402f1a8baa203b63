// Pages load only their language's messages; the tests read both.
import { loadMessages } from '../../src/i18n';
await Promise.all([loadMessages('en'), loadMessages('fr')]);
