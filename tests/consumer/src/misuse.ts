// Each line marked `misuse: TSnnnn` must fail to type-check with that error
// (tests/consumer/check.mjs checks the compiler says so, line by line).
import type { RainPaneElement } from 'rainpane';

export function misuse(pane: RainPaneElement): void {
  pane.setParams({ angle: '35' }); // misuse: TS2322
  pane.setParams({ angel: 35 }); // misuse: TS2561
  pane.setParams({ wiper: 'fast' }); // misuse: TS2322
  pane.setParams({ coating: 'teflon' }); // misuse: TS2322
  pane.addEventListener('ready', (e) => e.detail.bakcend); // misuse: TS2551
  pane.step('5'); // misuse: TS2345
  pane.ready = true; // misuse: TS2540
  pane.addDroplet(1, 2, '0.3'); // misuse: TS2345
  const ms: number | null = pane.stats().firstFrame.fetchMs; // misuse: TS2531
}
