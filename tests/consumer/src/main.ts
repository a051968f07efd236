// The app: one pane made from code, its backend from ?backend=, and a
// readiness flag the check script waits on.
import 'rainpane';
import type { RainPaneElement } from 'rainpane';
import { exercise } from './usage';

declare global {
  interface Window {
    consumer: { pane: RainPaneElement; ready: boolean; errors: string[]; changes: number };
  }
}

const q = new URLSearchParams(location.search);
const pane = document.createElement('rain-pane');
pane.setAttribute('backend', q.get('backend') ?? 'auto');
pane.setAttribute('preset', 'fig9');
window.consumer = { pane, ready: false, errors: [], changes: 0 };
pane.addEventListener('error', (e) => window.consumer.errors.push(e.detail.message));
pane.addEventListener('change', () => { window.consumer.changes += 1; });
pane.addEventListener('ready', (e) => {
  if (e.detail.backend !== 'webgpu' && e.detail.backend !== 'webgl2') throw new Error('no backend');
  exercise(pane);
  window.consumer.ready = true;
});
document.body.append(pane);
