import { defineConfig } from 'vite';

export default defineConfig({
  build: {
    outDir: 'dist', target: 'es2022', chunkSizeWarningLimit: 2000,
    // The app, and the page `coif render` drives.
    rollupOptions: { input: { main: 'index.html', render: 'render.html' } },
  },
  worker: { format: 'es' },
});
