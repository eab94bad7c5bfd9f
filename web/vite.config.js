import { defineConfig } from 'vite';

// armd serves web/dist as plain static files, so everything (three.js, uPlot, styles) is bundled
// into hashed assets and nothing is fetched from another origin at run time.
export default defineConfig({
  base: './',
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    assetsInlineLimit: 0,
    chunkSizeWarningLimit: 900,
  },
});
