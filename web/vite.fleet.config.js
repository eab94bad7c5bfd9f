import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';

// The plant view (`armd fleet serve`, docs/fleet.md "Plant view") is a bundle of its own in
// dist/fleet, the web root armd fleet serve defaults to: it shares the operator page's contract,
// token store and styles, and ships none of its three.js or uPlot. Built after the operator
// page, whose build empties dist.
export default defineConfig({
  root: fileURLToPath(new URL('./fleet', import.meta.url)),
  base: './',
  build: {
    outDir: '../dist/fleet',
    emptyOutDir: true,
    assetsInlineLimit: 0,
  },
});
