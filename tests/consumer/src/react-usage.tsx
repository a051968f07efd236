// React 19's JSX for <rain-pane>, typed by 'rainpane/react'.
import type {} from 'rainpane/react';

export const Rain = () => <rain-pane preset="fig12" angle={35} rain-rate="600" controls="basic" transparent style={{ height: 400 }} />;
// A guest on the page: runs under reduced motion, full resolution, its own budget.
export const Guest = () => <rain-pane motion="always" render-scale="full" frame-budget={20} />;
