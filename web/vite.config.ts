import { defineConfig } from 'vite';

// The demo table: `npm run dev` serves it, `npm run build:demo` writes
// dist-demo/ (relative paths, so any static server can host it).
export default defineConfig({
  root: 'demo',
  base: './',
  build: { outDir: '../dist-demo', emptyOutDir: true, target: 'es2022', chunkSizeWarningLimit: 1000 },
  server: { port: 5173, host: true },
  preview: { port: 4173, host: true },
});
