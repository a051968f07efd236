// The main page: one full-window <rain-pane>, its state kept in the URL so a
// view can be shared as a link (?preset=fig12&angle=35&rain=600&scene=night…:
// every parameter's URL key is in docs/api.md's table).
import { paneToUrl, urlToAttributes, urlToParams } from './url-state.js';

const pane = /** @type {import('./rain-pane.js').RainPaneElement} */ (document.getElementById('pane'));
urlToAttributes(pane, new URLSearchParams(location.search));
// Define the element only now, so it starts with the URL's settings.
await import('./rain-pane.js');

function toUrl() {
  if (!pane.ready) return;
  const next = '?' + paneToUrl(pane, new URLSearchParams(location.search));
  if (next !== location.search) history.replaceState(null, '', next + location.hash);
}

// A shared run (#run=…, pane.shareLink()): replayed once the pane is up.
// A refused link is named in the pane, which keeps its own run.
function replayFromLink() {
  if (location.hash.startsWith('#run=')) pane.replayLink(location.href).catch((e) => console.error(e.message));
}

pane.addEventListener('ready', () => {
  toUrl();
  pane.addEventListener('change', toUrl);
  replayFromLink();
}, { once: true });
window.addEventListener('hashchange', replayFromLink);
// Back and forward through the page's history: the address's settings again.
window.addEventListener('popstate', () => {
  try { pane.setParams(urlToParams(new URLSearchParams(location.search)), { source: 'url' }); } catch (e) { console.error(e.message); }
});
pane.addEventListener('error', (e) => { if (e.detail.fatal) console.error(e.detail.message); });
// The page's pane, for the console and the end-to-end tests.
/** @type {any} */ (window).rainpane = pane;
