// Made from src/pane/param_table.rs and src/pane/spec.rs by `RAINPANE_BLESS=1 cargo test --test spec`: edit those, not this.

export type RainPanePreset = 'rain' | 'fig8' | 'fig9' | 'fig10' | 'fig11' | 'fig12' | 'car' | 'bus';
export type RainPaneScene = 'day' | 'night' | 'test' | 'photos' | 'panorama' | 'photo' | 'video';
export type RainPaneView = 'rendered' | 'mass' | 'affinity';
export type RainPaneRule = 'paper' | 'blend';
export type RainPaneWiper = 'off' | 'intermittent' | 'low' | 'high';
export type RainPaneCoating = 'paper' | 'treated' | 'superhydrophobic' | 'custom';
export type RainPaneRetention = 'paper' | 'furmidge';
export type RainPaneBackend = 'auto' | 'webgpu' | 'webgl2';
export type RainPaneControls = 'none' | 'basic' | 'full';
export type RainPaneTilt = 'off' | 'device';
export type RainPaneMotion = 'auto' | 'always';
export type RainPaneRenderScale = 'auto' | 'full';
export type RainPaneFace = 'right' | 'left' | 'top' | 'bottom' | 'front' | 'back';

/** Every parameter setParams takes and params() returns. */
export interface RainPaneParams {
  /** One of the paper's figures, or the rainy window; a new one starts its own water. @default "rain" */
  preset: RainPanePreset;
  /** The pane's inclination φ from the horizontal: degrees in 0..=90. @default 90 */
  angle: number;
  /** Raindrops landing a second per square metre: drops/s/m² in 0..=1000000. @default 400 */
  rainRate: number;
  /** The lattice's pitch: cm in 0.01..=10. @default 0.2 */
  pitch: number;
  /** What the glass is coated with: its retention, contact angles and residual water (later keys may change them). @default "paper" */
  coating: RainPaneCoating;
  /** How the contact line holds a droplet: the paper's constant, or Furmidge's law from θ_A and θ_R. @default "paper" */
  retention: RainPaneRetention;
  /** The glass's shape: the paper's flat plate, a cylinder, or a windshield curved both ways. @default "flat" */
  curve: 'flat' | 'cylinder' | 'windshield';
  /** A cylinder's radius, or a windshield's across the glass (at least the pane's half-width ÷ 90°): cm in 1..=1000000. @default 150 */
  curveRadius: number;
  /** Which way a cylinder's axis runs on the pane. @default "down" */
  curveAxis: 'down' | 'across';
  /** A windshield's radius down the glass: cm in 1..=1000000. @default 800 */
  crownRadius: number;
  /** Eq. 1: the static critical mass m_c^s(90°): g above 0, up to 1000. @default 0.15 */
  mcs: number;
  /** Eq. 7: the dynamic critical mass m_c^d(90°): g above 0, up to 1000. @default 0.08 */
  mcd: number;
  /** Eq. 2: w1(90°, k) for the three points below, k = −1, 0, +1: three numbers, each a value above 0, up to 1. @default [0.8, 1, 0.8] */
  w1: [number, number, number];
  /** Eq. 3: the mass left behind, m_min: g above 0, up to 1000. @default 0.001 */
  mMin: number;
  /** Eq. 3: m_max: g above 0, up to 1000. @default 0.1 */
  mMax: number;
  /** Eq. 2: the weight of water already on the way: a value above 0, up to 1. @default 0.1 */
  w2: number;
  /** Eq. 5: the acceleration on dry glass, a_d(90°): cm/s² in 0..=10000. @default 4 */
  ad: number;
  /** Eq. 7: the deceleration below m_c^d, a'_d: cm/s² in 0..=10000. @default 4 */
  adPrime: number;
  /** Eq. 6: the acceleration on wet glass, a_w(90°): cm/s² in 0..=10000. @default 5 */
  aw: number;
  /** The contact angle θ (eq. 9–11): degrees in 1..=179. @default 60 */
  theta: number;
  /** The advancing contact angle θ_A: degrees in 1..=179. @default 70 */
  thetaA: number;
  /** The receding contact angle θ_R: degrees in 1..=179. @default 50 */
  thetaR: number;
  /** The glass's mean affinity for water: a value in 0..=1. @default 0.65 */
  affinityMean: number;
  /** How much the affinity varies over the glass: a value in 0..=1. @default 0.35 */
  affinityContrast: number;
  /** The size of the affinity's patches: cm in 0.01..=10000. @default 4 */
  affinityScale: number;
  /** The lightest raindrop: g above 0, up to 1000. @default 0.002 */
  rainMassMin: number;
  /** The heaviest raindrop: g above 0, up to 1000. @default 0.04 */
  rainMassMax: number;
  /** A raindrop landing on water joins it. @default true */
  join: boolean;
  /** Droplets that touch merge (§2.3). @default true */
  coalesce: boolean;
  /** Water lost to the air along a wet path: g/s/cm in 0..=1. @default 0.0005 */
  evaporation: number;
  /** The windshield's wipers. @default "off" */
  wiper: RainPaneWiper;
  /** Blades: 1 or 2: a whole number in 1..=2. @default 2 */
  wiperBlades: number;
  /** A wiper from its pivot to its tip: cm in 1..=1000. @default 30 */
  wiperLength: number;
  /** The rubber's length, up to the wiper's: cm in 0.5..=1000. @default 22 */
  wiperBlade: number;
  /** The angle a wiper sweeps: degrees in 1..=180. @default 100 */
  wiperSweep: number;
  /** The pivots below the pane's lower edge: cm in 0..=1000. @default 3 */
  wiperPivot: number;
  /** Water a blade leaves behind a centimetre: g in 0..=0.1. @default 0.0001 */
  wiperFilm: number;
  /** Fog inside the pane, 0..1 (a finger wipes it): a value in 0..=1. @default 0 */
  humidity: number;
  /** The rain's fine spray on the outside, 0..1: a value in 0..=1. @default 0 */
  mist: number;
  /** The pane turned in its plane: gravity's way down it (0 = straight down): degrees in -3600..=3600. @default 0 */
  roll: number;
  /** Air over the glass (a car's head wind): km/h in 0..=500. @default 0 */
  windSpeed: number;
  /** The wind's way on the pane (180 = up it): degrees in -3600..=3600. @default 180 */
  windDirection: number;
  /** What lies behind the pane. @default "day" */
  scene: RainPaneScene;
  /** The view through the pane, or the lattice's mass or affinity. @default "rendered" */
  view: RainPaneView;
  /** The paper's one-direction rule at each interface, or the Fresnel blend. @default "paper" */
  rule: RainPaneRule;
  /** Clear where the glass is dry: drops over the page. @default false */
  transparent: boolean;
  /** Each pixel anti-aliased: the droplets' share of it from their footprints, its look-ups over its rays' spread (else one ray through its centre, the paper's); the frame costs more. @default false */
  antialias: boolean;
  /** The lens's diameter (0 = the paper's pinhole): cm in 0..=10. @default 0.4 */
  aperture: number;
  /** Where the lens is focused, from the eye: cm in 1..=100000. @default 50 */
  focus: number;
}

/** What stats() returns. */
export interface RainPaneStats {
  /** The GPU path drawing it */
  backend: 'webgpu' | 'webgl2' | 'none';
  /** Frames a second */
  fps: number;
  /** The rained-on window made so far, 0..1 (1 when done or not asked) */
  weathering: number;
  /** Main-thread milliseconds spent making it */
  weatheredMs: number;
  /** When it was swapped in (performance.now()) */
  weatheredAtMs: number | null;
  /** Milliseconds a frame's call takes */
  frameMs: number;
  /** Milliseconds a step takes */
  simMs: number;
  /** Droplets running */
  running: number;
  /** Lattice points with water */
  wetPoints: number;
  /** Water on the pane, g */
  totalMass: number;
  /** Water fed so far, g */
  fedMass: number;
  /** Raindrops that have landed on the glass so far (each one an impact in the sound) */
  raindrops: number;
  /** Water that ran off, g */
  drainedMass: number;
  /** Water that evaporated, g */
  evaporatedMass: number;
  /** Fog inside, g */
  fogMass: number;
  /** Fog condensed so far, g */
  fogCondensed: number;
  /** Fog evaporated so far, g */
  fogEvaporated: number;
  /** Fog a finger moved, g */
  fogWiped: number;
  /** Mist outside, g */
  mistMass: number;
  /** The eye to the glass, cm */
  glassDistance: number;
  /** Steps simulated */
  steps: number;
  /** Seconds simulated */
  time: number;
  /** Paused */
  paused: boolean;
  /** The preset */
  preset: RainPanePreset;
  /** Where the wipers are in their cycle */
  wiperPhase: number;
  /** Water the blades carry, g */
  wiperBead: number;
  /** The background */
  scene: RainPaneScene;
  /** The built-in street is made at full resolution */
  sceneReady: boolean;
  /** The drawing buffer's width, px */
  width: number;
  /** The drawing buffer's height, px */
  height: number;
  /** The glass's width, cm (the lattice's points times its pitch) */
  paneWidthCm: number;
  /** The glass's height, cm */
  paneHeightCm: number;
  /** The seed the water started from */
  seed: number;
  /** The GPU device is lost (being replaced) */
  lost: boolean;
  /** Why the last device was lost, if one was */
  lostReason?: string;
  /** Frames shown: drawn, or kept where nothing changed */
  frames: number;
  /** The GPU's own time for a recent frame, ms (timestamp queries: WebGPU) */
  gpuMs?: number;
  /** Frames that drew (a still pane draws none and submits nothing) */
  framesDrawn: number;
  /** Devices replaced */
  recoveries: number;
  /** The GPU was given back (out of the page) */
  gpuReleased: boolean;
  /** Pixels traced in the last frame */
  tracedPixels: number;
  /** Pixels in the frame */
  pixels: number;
  /** Caps drawn in the last frame */
  capsDrawn: number;
  /** Times the pane without water was drawn */
  dryDraws: number;
  /** The last GPU error, if any */
  lastError?: string;
  /** When the first frame was drawn (performance.now()) */
  firstFrameMs?: number;
  /** Seen: in the viewport of a visible tab (it steps and draws only then) */
  visible: boolean;
  /** Canvas pixels per CSS pixel now (render-scale, frame-budget) */
  renderScale: number;
  /** The frame call's main-thread milliseconds (simulation step included), median of the last 60 frames */
  cpuMs: number;
  /** Where the time to the first frame (firstFrameMs) went, ms: the page's and the element's modules until the pane began to start, the wasm build's download (null where the browser does not name the file) and compile after it, the pane with the first frame's scene (the street's front face sharp where the frame sees it, the rest from a quick pass), the adapter and device, the pipelines, the first frame's call; null before it */
  firstFrame: { modulesMs: number; fetchMs: number | null; compileMs: number; sceneMs: number; deviceMs: number; pipelinesMs: number; drawMs: number } | null;
  /** What the automatic render scale measures: "gpu" (timestamp queries) or "cadence" (the frame interval) */
  scaleBy: 'gpu' | 'cadence';
}

/** A background file read, or refused and why. */
export interface RainPaneFaceStatus {
  ok: boolean;
  /** Still decoding: the next report for this face says how it went. */
  pending?: boolean;
  face: RainPaneFace | null;
  file?: string;
  kind?: string;
  width?: number;
  height?: number;
  error?: string;
}

/** What loadPanorama, loadPhoto and setBackground resolve to. */
export interface RainPaneBackgroundResult {
  ok: boolean;
  kind: 'panorama' | 'photo' | 'video';
  width?: number;
  height?: number;
  error?: string;
}

/** One interface the ray met (Fig. 6). */
export interface RainPaneRayEvent {
  surface: string;
  point: [number, number, number];
  pane: [number, number];
  n1: number;
  n2: number;
  incidenceDeg: number;
  refractionDeg: number | null;
  reflectance: number;
  transmittance: number;
  followed: string;
  tir: boolean;
}

/** The ray through one pixel, as the CPU reference traces it. */
export interface RainPaneRay {
  x: number;
  y: number;
  hitPane: boolean;
  enteredWater: boolean;
  reflections: number;
  endedInRoom: boolean;
  face: RainPaneFace;
  texel: [number, number];
  colour: [number, number, number];
  events: RainPaneRayEvent[];
  [more: string]: unknown;
}

/** One change to a run, as pane.actions() logs it. */
export type RainPaneAction =
  | ['steps', number, number]
  | ['params', Partial<RainPaneParams>]
  | ['droplet', number, number, number]
  | ['wipe', number, number, number, number, number]
  | ['scatter', number, number, number]
  | ['weathered'] | ['no-weathering'] | ['pause'] | ['play'];

/** The run since the last reset (pane.actions()), for pane.replay(). */
export interface RainPaneRunLog {
  format: 'rainpane-log';
  version: number;
  model: number;
  preset: RainPanePreset;
  seed: number;
  params: RainPaneParams;
  actions: RainPaneAction[];
}

/** What pane.renderSound() resolves with. */
export interface RainPaneSound {
  /** Stereo, the run's length and half a second of the glass's ring after it. */
  buffer: AudioBuffer;
  /** Seconds of simulated time the log ran. */
  seconds: number;
  /** Raindrops that landed in the replayed run. */
  raindrops: number;
  /** When each impact sounds, seconds from the buffer's start, one a raindrop. */
  impacts: number[];
}

/** What pane.replay() resolves with. */
export interface RainPaneReplayed {
  steps: number;
  time: number;
  paused: boolean;
  backgroundKept: boolean;
}

/** A followed droplet and its moves (§2). */
export interface RainPaneFollow {
  mass: number;
  /** The glass's slope where the droplet is, degrees (curved glass: its own there). */
  phiDeg: number;
  /** The force on it (gravity's share and the wind), dyn, and its direction, degrees from down the pane. */
  forceDyn: number;
  forceDeg: number;
  mcs: number;
  mcd: number;
  running: boolean;
  velocity: number;
  contactAngleDeg: number;
  moves: Record<string, unknown>[];
  [more: string]: unknown;
}

/** One entry of RainPaneElement.paramSpec: a page can build its own controls from them. */
export interface RainPaneParamSpec {
  readonly name: string;
  readonly type: 'number' | 'integer' | 'numbers' | 'boolean' | 'mode' | 'text';
  /** Whether setParams takes it (else the element's attribute or URL key only). */
  readonly setParams: boolean;
  readonly unit?: string;
  readonly min?: number;
  readonly max?: number;
  /** min itself is not allowed. */
  readonly aboveMin?: boolean;
  readonly values?: readonly { readonly value: string; readonly label: string }[];
  /** What a value should be, in words. */
  readonly expected: string;
  readonly default: number | boolean | string | readonly number[] | null;
  readonly doc: string;
  readonly attribute: string | null;
  readonly url: string | null;
  readonly control: { readonly panel: 'basic' | 'full' | 'advanced'; readonly label: string; readonly min: number; readonly max: number; readonly step: number } | null;
}

/** The details of <rain-pane>'s events. */
export interface RainPaneEventMap {
  /** The pane is drawing; the API may be called. */
  ready: CustomEvent<{ backend: 'webgpu' | 'webgl2' }>;
  /** Something went wrong (fatal: the pane stopped); the message says what. */
  error: CustomEvent<{ message: string; fatal: boolean }>;
  /** Parameters changed, with their new values and where the change came from; 'background': loadFaces, loadPanorama, loadPhoto or setBackground put a background in place (changed names its scene). It bubbles. */
  change: CustomEvent<{ changed: Partial<RainPaneParams>; source: 'api' | 'panel' | 'attribute' | 'url' | 'replay' | 'background' }>;
  /** A background file was read, or refused and why. */
  facestatus: CustomEvent<RainPaneFaceStatus>;
  /** inspectRay traced a ray. */
  inspect: CustomEvent<RainPaneRay>;
  /** The followed droplet moved. */
  follow: CustomEvent<RainPaneFollow>;
  /** A clip's progress; the last also says how it was made (realtime: false, frame by frame). */
  record: CustomEvent<{ frame: number; frames: number; realtime?: boolean; codec?: string; msPerFrame?: number }>;
  /** A replay's progress, in steps of the log. */
  replay: CustomEvent<{ step: number; steps: number }>;
}

/** Its attributes, as HTML gives them (strings; a boolean by its presence). */
export interface RainPaneAttributes {
  /** One of the paper's figures, or the rainy window; a new one starts its own water. @default "rain" */
  'preset'?: 'rain' | 'fig8' | 'fig9' | 'fig10' | 'fig11' | 'fig12' | 'car' | 'bus';
  /** The random seed the water starts from (reset(seed) later): a whole number in 0..=9007199254740991. @default 1 */
  'seed'?: number | string;
  /** Which GPU path draws it. @default "auto" */
  'backend'?: 'auto' | 'webgpu' | 'webgl2';
  /** The controls panel. @default "none" */
  'controls'?: 'none' | 'basic' | 'full';
  /** A photo, panorama or video URL, or a CSS selector of a page element, behind the pane */
  'background'?: string;
  /** The pane's angle and roll from how the phone is held. @default "off" */
  'tilt'?: 'off' | 'device';
  /** A click shows the ray of Fig. 6 through that pixel and follows the droplet there. @default false */
  'inspect'?: boolean | '';
  /** Under prefers-reduced-motion the pane waits after its first frame with a play button; always: it runs anyway. @default "auto" */
  'motion'?: 'auto' | 'always';
  /** auto: canvas pixels lowered (down to half a CSS pixel) to keep each frame in its budget, raised back when there is room; full: the device's pixels (up to 2 a CSS pixel). @default "auto" */
  'render-scale'?: 'auto' | 'full';
  /** The frame time render-scale="auto" keeps to: ms in 4..=1000. @default 16.7 */
  'frame-budget'?: number | string;
  /** The rain's own sound, made from the simulation's impacts, streams, wipers and wind; on: it starts at the visitor's first click or key on the page. @default "off" */
  'sound'?: 'off' | 'on';
  /** How loud the sound is, 0..1: a value in 0..=1. @default 0.5 */
  'volume'?: number | string;
  /** The pane's inclination φ from the horizontal: degrees in 0..=90. @default 90 */
  'angle'?: number | string;
  /** Raindrops landing a second per square metre: drops/s/m² in 0..=1000000. @default 400 */
  'rain-rate'?: number | string;
  /** What the glass is coated with: its retention, contact angles and residual water (later keys may change them). @default "paper" */
  'coating'?: 'paper' | 'treated' | 'superhydrophobic' | 'custom';
  /** The glass's shape: the paper's flat plate, a cylinder, or a windshield curved both ways. @default "flat" */
  'curve'?: 'flat' | 'cylinder' | 'windshield';
  /** A cylinder's radius, or a windshield's across the glass (at least the pane's half-width ÷ 90°): cm in 1..=1000000. @default 150 */
  'curve-radius'?: number | string;
  /** Which way a cylinder's axis runs on the pane. @default "down" */
  'curve-axis'?: 'down' | 'across';
  /** A windshield's radius down the glass: cm in 1..=1000000. @default 800 */
  'crown-radius'?: number | string;
  /** The windshield's wipers. @default "off" */
  'wiper'?: 'off' | 'intermittent' | 'low' | 'high';
  /** Fog inside the pane, 0..1 (a finger wipes it): a value in 0..=1. @default 0 */
  'humidity'?: number | string;
  /** The rain's fine spray on the outside, 0..1: a value in 0..=1. @default 0 */
  'mist'?: number | string;
  /** The pane turned in its plane: gravity's way down it (0 = straight down): degrees in -3600..=3600. @default 0 */
  'roll'?: number | string;
  /** Air over the glass (a car's head wind): km/h in 0..=500. @default 0 */
  'wind-speed'?: number | string;
  /** The wind's way on the pane (180 = up it): degrees in -3600..=3600. @default 180 */
  'wind-direction'?: number | string;
  /** What lies behind the pane. @default "day" */
  'scene'?: 'day' | 'night' | 'test' | 'photos' | 'panorama' | 'photo' | 'video';
  /** The view through the pane, or the lattice's mass or affinity. @default "rendered" */
  'view'?: 'rendered' | 'mass' | 'affinity';
  /** The paper's one-direction rule at each interface, or the Fresnel blend. @default "paper" */
  'rule'?: 'paper' | 'blend';
  /** Clear where the glass is dry: drops over the page. @default false */
  'transparent'?: boolean | '';
  /** Each pixel anti-aliased: the droplets' share of it from their footprints, its look-ups over its rays' spread (else one ray through its centre, the paper's); the frame costs more. @default false */
  'antialias'?: boolean | '';
  /** The lens's diameter (0 = the paper's pinhole): cm in 0..=10. @default 0.4 */
  'aperture'?: number | string;
  /** Where the lens is focused, from the eye: cm in 1..=100000. @default 50 */
  'focus'?: number | string;
}

/**
 * <rain-pane>: water droplets running down a glass pane (Kaneda, Kagawa and
 * Yamashita), simulated and drawn with WebGPU or WebGL2.
 */
export declare class RainPaneElement extends HTMLElement {
  /** Every public parameter, for building controls. */
  static readonly paramSpec: readonly RainPaneParamSpec[];
  static readonly observedAttributes: readonly string[];
  /** Milliseconds out of the document before the GPU device is given back (3000). */
  releaseDelayMs: number;
  /** The canvas it draws on, in its shadow root (a fresh one after a lost device), for a page that captures it. */
  readonly canvas: HTMLCanvasElement | null;
  /** Whether it has started (its "ready" event has fired); the methods throw until then. */
  readonly ready: boolean;
  /** Sets any of the parameters, all or nothing: a bad value throws an Error naming it and changes nothing. The change event names options.source (api). */
  setParams(params: Partial<RainPaneParams>, options?: { source?: 'api' | 'url' }): void;
  /** Every parameter; setParams(params()) changes nothing. */
  params(): RainPaneParams;
  /** What the pane shows now, in words (the canvas's description for screen readers): the preset, the rain, the glass's angle, the droplets, those running, the share of the glass wet, the wipers. */
  describe(): string;
  /** The pane once it has started (at once if it has), for wiring each part of a page to its own pane: a pane starts when it first comes near the viewport. Rejects with the pane's words where it cannot start. */
  whenReady(): Promise<RainPaneElement>;
  /** What the pane is doing now. */
  stats(): RainPaneStats;
  /** Stops the water (the picture stays). */
  pause(): void;
  /** Goes on after pause(). */
  play(): void;
  /** n steps of 1/60 s (1..=6000), paused or not. */
  step(n?: number): void;
  /** The same preset again from a seed, keeping the parameters. */
  reset(seed?: number): void;
  /** Another preset, its own water and parameters. */
  setPreset(name: RainPanePreset, seed?: number): void;
  /** A finger wiping the fog at canvas pixel (x, y); whether it was on the pane. */
  wipe(x: number, y: number, radiusPx?: number): boolean;
  /** The ray through canvas pixel (x, y), traced by the CPU reference (Fig. 6). */
  inspectRay(x: number, y: number): RainPaneRay;
  /** Follows the droplet at canvas pixel (x, y); "follow" events as it moves. */
  followDroplet(x: number, y: number): RainPaneFollow;
  /** Stops following. */
  unfollow(): void;
  /** The droplet followDroplet follows, as it is now: what the last "follow" event carried (null: none followed). */
  followed(): RainPaneFollow | null;
  /** Puts a droplet of grams (0.3 when left out) where canvas pixel (x, y) sees the pane, as a click does; whether it was on the pane. */
  addDroplet(x: number, y: number, grams?: number): boolean;
  /** Draws the current view now, so that the canvas can be read in the same task (drawImage, toDataURL). */
  redraw(): void;
  /** What the live plots draw: the ledger, the masses, eq. 1–3. */
  plotData(): Record<string, unknown>;
  /** The simulation and its preset as bytes, for loadState here or on another page. */
  saveState(): Uint8Array;
  /** Puts back what saveState returned; anything else throws and changes nothing. */
  loadState(bytes: Uint8Array | ArrayBuffer): void;
  /** A picture of the current view drawn again at width × height (1..=4096; the canvas's size by default), PNG by default, the transparent layer's alpha kept in PNG and WebP; quality 0..1 for JPEG and WebP. Bad options reject and nothing changes. */
  toBlob(options?: { type?: 'image/png' | 'image/jpeg' | 'image/webp'; width?: number; height?: number; quality?: number }): Promise<Blob>;
  /** A clip rendered frame by frame at dt = 1/fps from the pane's state (10 s at 30 fps, the canvas's size, WebM by default), the same on any machine; the live pane then goes on from where it was. audio: the rain's sound as an audio track (Opus in WebM, AAC in MP4), made from the same steps. Progress as record events; signal cancels it. Bad options reject and nothing changes. */
  record(options?: { seconds?: number; fps?: number; width?: number; height?: number; type?: 'video/webm' | 'video/mp4'; bitrate?: number; audio?: boolean; signal?: AbortSignal }): Promise<Blob>;
  /** The run since the last reset as its actions: the seed, the preset and every parameter at the reset, then each step with its dt, parameter change, droplet, wipe, pause and play. Throws where the water came from loadState. */
  actions(): RainPaneRunLog;
  /** Runs a log again and puts the result in place: the same water, ledger and pixels at the same simulated time. At once by default (in slices, the pane drawing on); pace: simulated seconds a second to watch it as it went (1: as it was). A damaged log, one too long or of another version rejects naming why, and the pane keeps its state. Progress as replay events. */
  replay(log: RainPaneRunLog, options?: { signal?: AbortSignal; pace?: number }): Promise<RainPaneReplayed>;
  /** The sound of a run log (what actions() returned), rendered offline from the replayed run's own impacts, streams, wipers and wind, whatever the sound attribute says; the pane's run is left as it is. sampleRate 8000..=96000 (48000). */
  renderSound(log: RainPaneRunLog, options?: { sampleRate?: number }): Promise<RainPaneSound>;
  /** This page's address with the run since the last reset in its #run= fragment (deflated, base64url). */
  shareLink(): Promise<string>;
  /** Replays the run a shareLink() address carries; a damaged or over-long link rejects naming why, and the pane keeps its state. */
  replayLink(link: string): Promise<RainPaneReplayed>;
  /** Six cube-face photos, by their file names or by hand. */
  loadFaces(input: FileList | File[] | string[] | Partial<Record<RainPaneFace, File | string>>): Promise<RainPaneFaceStatus[]>;
  /** A 360° panorama (2:1) behind the pane. */
  loadPanorama(src: File | Blob | string): Promise<RainPaneBackgroundResult>;
  /** One photo as the view ahead, spanning fov degrees across (60). */
  loadPhoto(src: File | Blob | string, options?: { fov?: number }): Promise<RainPaneBackgroundResult>;
  /** A moving background: a page element (or its selector), a stream, a video file, or 'webcam'. */
  setBackground(source: HTMLImageElement | HTMLVideoElement | HTMLCanvasElement | MediaStream | File | Blob | string, options?: { fov?: number }): Promise<RainPaneBackgroundResult>;
  addEventListener<K extends keyof RainPaneEventMap>(type: K, listener: (this: RainPaneElement, ev: RainPaneEventMap[K]) => unknown, options?: boolean | AddEventListenerOptions): void;
  addEventListener<K extends keyof HTMLElementEventMap>(type: K, listener: (this: RainPaneElement, ev: HTMLElementEventMap[K]) => unknown, options?: boolean | AddEventListenerOptions): void;
  addEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | AddEventListenerOptions): void;
  removeEventListener<K extends keyof RainPaneEventMap>(type: K, listener: (this: RainPaneElement, ev: RainPaneEventMap[K]) => unknown, options?: boolean | EventListenerOptions): void;
  removeEventListener<K extends keyof HTMLElementEventMap>(type: K, listener: (this: RainPaneElement, ev: HTMLElementEventMap[K]) => unknown, options?: boolean | EventListenerOptions): void;
  removeEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | EventListenerOptions): void;
}

declare global {
  interface HTMLElementTagNameMap {
    'rain-pane': RainPaneElement;
  }
}
