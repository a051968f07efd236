// Made from src/pane/param_table.rs and src/pane/spec.rs by `RAINPANE_BLESS=1 cargo test --test spec`: edit those, not this.
// `import 'rainpane/react'` (types only) makes <rain-pane> a JSX element in React 19.
import type { DetailedHTMLProps, HTMLAttributes } from 'react';
import type { RainPaneAttributes, RainPaneElement } from './rain-pane.js';

export type RainPaneProps = DetailedHTMLProps<HTMLAttributes<RainPaneElement>, RainPaneElement> & RainPaneAttributes;

declare module 'react' {
  namespace JSX {
    interface IntrinsicElements {
      'rain-pane': RainPaneProps;
    }
  }
}
