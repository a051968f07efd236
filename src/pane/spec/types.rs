//! `www/rain-pane.d.ts` and `www/react.d.ts`, from the parameter table and
//! the lists of `pane::spec`.

use super::{defaults, param_doc, ts_type, ELEMENT_STATS, EVENTS, FIELDS, GENERATED, METHODS, READONLY_FIELDS, STATS};
use crate::pane::param_table::{Kind, Scope, TABLE};
use std::fmt::Write;

fn doc_comment(out: &mut String, indent: &str, doc: &str) {
    let _ = writeln!(out, "{indent}/** {doc} */");
}

/// `www/rain-pane.d.ts`.
pub fn dts() -> String {
    let defaults = defaults();
    let mut o = String::new();
    let _ = writeln!(o, "// {GENERATED}\n");
    let modes = [
        ("RainPanePreset", "preset"),
        ("RainPaneScene", "scene"),
        ("RainPaneView", "view"),
        ("RainPaneRule", "rule"),
        ("RainPaneWiper", "wiper"),
        ("RainPaneCoating", "coating"),
        ("RainPaneRetention", "retention"),
        ("RainPaneBackend", "backend"),
        ("RainPaneControls", "controls"),
        ("RainPaneTilt", "tilt"),
        ("RainPaneMotion", "motion"),
        ("RainPaneRenderScale", "renderScale"),
    ];
    for (ty, name) in modes {
        let s = TABLE.iter().find(|s| s.name == name).expect("in the table");
        let _ = writeln!(o, "export type {ty} = {};", ts_type(&s.kind));
    }
    o.push_str("export type RainPaneFace = 'right' | 'left' | 'top' | 'bottom' | 'front' | 'back';\n\n");
    o.push_str("/** Every parameter setParams takes and params() returns. */\nexport interface RainPaneParams {\n");
    for s in TABLE.iter().filter(|s| s.scope == Scope::Params) {
        doc_comment(&mut o, "  ", &param_doc(s, &defaults));
        let ty = match modes.iter().find(|(_, name)| *name == s.name) {
            Some((ty, _)) => ty.to_string(),
            None => ts_type(&s.kind),
        };
        let _ = writeln!(o, "  {}: {ty};", s.name);
    }
    o.push_str("}\n\n/** What stats() returns. */\nexport interface RainPaneStats {\n");
    let pane = STATS.iter().map(|s| (s.name, s.ts, s.doc, s.optional));
    for (name, ts, doc, optional) in pane.chain(ELEMENT_STATS.iter().map(|m| (m.name, m.ts, m.doc, false))) {
        doc_comment(&mut o, "  ", doc);
        let opt = if optional { "?" } else { "" };
        let _ = writeln!(o, "  {name}{opt}: {ts};");
    }
    o.push_str("}\n\n");
    o.push_str(TYPES);
    o.push_str("\n/** One entry of RainPaneElement.paramSpec: a page can build its own controls from them. */\n");
    o.push_str(PARAM_SPEC_TYPE);
    o.push_str("\n/** The details of <rain-pane>'s events. */\nexport interface RainPaneEventMap {\n");
    for e in EVENTS {
        doc_comment(&mut o, "  ", e.doc);
        let _ = writeln!(o, "  {}: CustomEvent<{}>;", e.name, e.ts);
    }
    o.push_str("}\n\n/** Its attributes, as HTML gives them (strings; a boolean by its presence). */\nexport interface RainPaneAttributes {\n");
    for s in TABLE.iter().filter(|s| s.attribute.is_some()) {
        doc_comment(&mut o, "  ", &param_doc(s, &defaults));
        let ty = match s.kind {
            Kind::Number { .. } | Kind::Integer { .. } => "number | string".to_string(),
            Kind::Boolean => "boolean | ''".into(),
            _ => ts_type(&s.kind),
        };
        let _ = writeln!(o, "  '{}'?: {ty};", s.attribute.expect("filtered"));
    }
    o.push_str(
        "}\n\n/**\n * <rain-pane>: water droplets running down a glass pane (Kaneda, Kagawa and\n * Yamashita), simulated and drawn with WebGPU or WebGL2.\n */\nexport declare class RainPaneElement extends HTMLElement {\n",
    );
    o.push_str("  /** Every public parameter, for building controls. */\n  static readonly paramSpec: readonly RainPaneParamSpec[];\n");
    o.push_str("  static readonly observedAttributes: readonly string[];\n");
    for fd in FIELDS {
        doc_comment(&mut o, "  ", fd.doc);
        let readonly = if READONLY_FIELDS.contains(&fd.name) {
            "readonly "
        } else {
            ""
        };
        let _ = writeln!(o, "  {readonly}{}: {};", fd.name, fd.ts);
    }
    for me in METHODS {
        doc_comment(&mut o, "  ", me.doc);
        let optional = ["seed", "radiusPx", "options", "n", "grams"];
        let args: Vec<_> = me
            .args
            .iter()
            .map(|(n, t)| format!("{n}{}: {t}", if optional.contains(n) { "?" } else { "" }))
            .collect();
        let _ = writeln!(o, "  {}({}): {};", me.name, args.join(", "), me.ts);
    }
    o.push_str(
        "  addEventListener<K extends keyof RainPaneEventMap>(type: K, listener: (this: RainPaneElement, ev: RainPaneEventMap[K]) => unknown, options?: boolean | AddEventListenerOptions): void;\n\
         \x20 addEventListener<K extends keyof HTMLElementEventMap>(type: K, listener: (this: RainPaneElement, ev: HTMLElementEventMap[K]) => unknown, options?: boolean | AddEventListenerOptions): void;\n\
         \x20 addEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | AddEventListenerOptions): void;\n\
         \x20 removeEventListener<K extends keyof RainPaneEventMap>(type: K, listener: (this: RainPaneElement, ev: RainPaneEventMap[K]) => unknown, options?: boolean | EventListenerOptions): void;\n\
         \x20 removeEventListener<K extends keyof HTMLElementEventMap>(type: K, listener: (this: RainPaneElement, ev: HTMLElementEventMap[K]) => unknown, options?: boolean | EventListenerOptions): void;\n\
         \x20 removeEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | EventListenerOptions): void;\n}\n\n\
         declare global {\n  interface HTMLElementTagNameMap {\n    'rain-pane': RainPaneElement;\n  }\n}\n",
    );
    o
}

const PARAM_SPEC_TYPE: &str = "export interface RainPaneParamSpec {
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
";

const TYPES: &str = "/** A background file read, or refused and why. */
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
";

/// `www/react.d.ts`: React 19's JSX for `<rain-pane>`.
pub fn react_dts() -> String {
    format!(
        "// {GENERATED}\n\
         // `import 'rainpane/react'` (types only) makes <rain-pane> a JSX element in React 19.\n\
         import type {{ DetailedHTMLProps, HTMLAttributes }} from 'react';\n\
         import type {{ RainPaneAttributes, RainPaneElement }} from './rain-pane.js';\n\n\
         export type RainPaneProps = DetailedHTMLProps<HTMLAttributes<RainPaneElement>, RainPaneElement> & RainPaneAttributes;\n\n\
         declare module 'react' {{\n  namespace JSX {{\n    interface IntrinsicElements {{\n      'rain-pane': RainPaneProps;\n    }}\n  }}\n}}\n"
    )
}
