import { defineConfig } from 'vite';
import { ISOLATION_HEADERS } from './src/server/static-server.ts';

export default defineConfig({
  build: {
    outDir: 'dist', target: 'es2022', chunkSizeWarningLimit: 2000,
    // The server reads it for the files the phone page needs (all it serves to the network).
    manifest: true,
    // The app, the page `coif render` drives, and the phone's rotor page.
    rollupOptions: { input: { main: 'index.html', render: 'render.html', phone: 'phone.html' } },
  },
  worker: { format: 'es' },
  // Cross-origin isolated as the Node server serves it, so regrowth may share memory with its workers.
  server: { headers: ISOLATION_HEADERS },
  preview: { headers: ISOLATION_HEADERS },
});
