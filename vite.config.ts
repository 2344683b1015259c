import { defineConfig } from 'vite';

export default defineConfig({
  build: {
    outDir: 'dist', target: 'es2022', chunkSizeWarningLimit: 2000,
    // The server reads it for the files the phone page needs (all it serves to the network).
    manifest: true,
    // The app, the page `coif render` drives, and the phone's rotor page.
    rollupOptions: { input: { main: 'index.html', render: 'render.html', phone: 'phone.html' } },
  },
  worker: { format: 'es' },
});
