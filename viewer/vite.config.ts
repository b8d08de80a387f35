import { defineConfig } from 'vite';

// Relative asset paths: dist/ works wherever `swarm-inspect view` serves it from.
export default defineConfig({
  base: './',
  build: { outDir: 'dist', emptyOutDir: true, chunkSizeWarningLimit: 1500 },
});
