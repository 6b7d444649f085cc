// Vite (build and dev server).
export default {
  base: './',
  build: { outDir: 'out/vite' },
  // The dev server pre-bundles dependencies into node_modules/.vite, away from the .wasm file that
  // crustmesh loads from next to its own module: serve crustmesh as it is.
  optimizeDeps: { exclude: ['crustmesh'] },
};
