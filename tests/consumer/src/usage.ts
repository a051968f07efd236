// Every method, property and event of <rain-pane>, typed: `tsc` checks this
// file against the package's declarations; `exercise` runs the harmless half.
import { RainPaneElement } from 'rainpane';
import type { RainPaneParams, RainPaneStats, RainPaneParamSpec, RainPaneEventMap, RainPaneRunLog, RainPaneReplayed, RainPaneAction } from 'rainpane';

export function exercise(pane: RainPaneElement): void {
  const p: RainPaneParams = pane.params();
  pane.setParams(p); // a round trip: changes nothing
  pane.setParams({ angle: 80, rainRate: 900, wiper: 'off', w1: [0.8, 1, 0.8], view: 'rendered', rule: 'paper' });
  pane.setParams({ humidity: 0.2 }, { source: 'url' });
  pane.setParams({ coating: 'treated', retention: 'furmidge', thetaR: 90 });
  const s: RainPaneStats = pane.stats();
  const frames: number = s.frames;
  const backend: 'webgpu' | 'webgl2' | 'none' = s.backend;
  // A guest on the page: where it is seen, its scale, its main-thread time.
  const seen: boolean = s.visible;
  const scale: number = s.renderScale;
  const cpu: number = s.cpuMs;
  // Frames drawn (a still pane draws none), and what the scale is measured by.
  const drawn: number = s.framesDrawn;
  const gpuMs: number | undefined = s.gpuMs;
  const by: 'gpu' | 'cadence' = s.scaleBy;
  void frames;
  void backend;
  // Where the time to the first frame went (null before it).
  const scene: number | undefined = s.firstFrame?.sceneMs;
  const fetched: number | null | undefined = s.firstFrame?.fetchMs;
  void [seen, scale, cpu, drawn, gpuMs, by, scene, fetched];
  pane.pause();
  pane.step(5);
  pane.play();
  const bytes: Uint8Array = pane.saveState();
  pane.loadState(bytes);
  pane.reset(3);
  pane.releaseDelayMs = 5000;
  // Started, its canvas, a droplet where a click would put one, drawn now.
  const ready: boolean = pane.ready;
  const canvas: HTMLCanvasElement | null = pane.canvas;
  if (ready && canvas) {
    const onGlass: boolean = pane.addDroplet(canvas.width / 2, canvas.height / 2);
    pane.addDroplet(10, 10, 0.05);
    void onGlass;
  }
  pane.redraw();
  // What it shows, in words (a screen reader's description), and a promise
  // of the pane once it has started.
  const words: string = pane.describe();
  void words;
  const started: Promise<RainPaneElement> = pane.whenReady();
  started.then((ready) => ready.setParams({ antialias: false, transparent: false })).catch(() => {});
  const f = pane.followed();
  if (f !== null) void f.moves;
  const spec: readonly RainPaneParamSpec[] = RainPaneElement.paramSpec;
  if (!spec.some((e) => e.name === 'angle' && e.type === 'number')) throw new Error('paramSpec');
}

export function everything(pane: RainPaneElement, file: File): void {
  pane.setPreset('fig12', 1);
  pane.setPreset('rain');
  const onPane: boolean = pane.wipe(10, 20, 8);
  void onPane;
  const ray = pane.inspectRay(1, 2);
  const entered: boolean = ray.enteredWater;
  void entered;
  const f = pane.followDroplet(3, 4);
  const mass: number = f.mass;
  void mass;
  pane.unfollow();
  void pane.plotData();
  void pane.loadFaces([file]);
  void pane.loadPanorama('pano.jpg').then((r) => r.ok);
  void pane.loadPhoto(file, { fov: 50 });
  void pane.setBackground('webcam');
  // Keeping what it shows: a picture at any size, a clip frame by frame.
  const picture: Promise<Blob> = pane.toBlob({ type: 'image/webp', width: 1920, height: 1080, quality: 0.9 });
  const clip: Promise<Blob> = pane.record({ seconds: 2, fps: 30, type: 'video/webm', bitrate: 2e6, signal: new AbortController().signal });
  void [picture, clip];
  pane.addEventListener('record', (e) => e.detail.frame / e.detail.frames + (e.detail.msPerFrame ?? 0));
  pane.addEventListener('ready', (e) => e.detail.backend);
  pane.addEventListener('error', (e) => e.detail.fatal && e.detail.message);
  pane.addEventListener('change', (e) => {
    const angle: number | undefined = e.detail.changed.angle;
    const source: 'api' | 'panel' | 'attribute' | 'url' | 'replay' | 'background' = e.detail.source;
    void angle;
    void source;
  });
  pane.addEventListener('facestatus', (e) => e.detail.ok);
  pane.addEventListener('inspect', (e) => e.detail.reflections);
  pane.addEventListener('follow', (e) => e.detail.velocity);
  pane.addEventListener('click', (e: MouseEvent) => e.clientX);
  const made: RainPaneElement = document.createElement('rain-pane');
  const found: RainPaneElement | null = document.querySelector('rain-pane');
  void made;
  void found;
  const detail: RainPaneEventMap['change']['detail'] = { changed: { wiper: 'high' }, source: 'api' };
  void detail;
  // A run's log: read here; replayed, shared and opened in `replays` below.
  const log: RainPaneRunLog = pane.actions();
  const first: RainPaneAction | undefined = log.actions[0];
  const seed: number = log.seed;
  void [first, seed];
  pane.addEventListener('replay', (e) => e.detail.step / e.detail.steps);
}

/** Replays, typed (not run by the app: each one replaces the pane's run). */
export async function replays(pane: RainPaneElement, log: RainPaneRunLog): Promise<boolean> {
  const done: RainPaneReplayed = await pane.replay(log, { pace: 1, signal: new AbortController().signal });
  const link: string = await pane.shareLink();
  const again: RainPaneReplayed = await pane.replayLink(link);
  return done.paused && again.backgroundKept && done.steps + done.time > 0;
}
