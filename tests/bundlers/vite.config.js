// Vite (build and dev server) needs no configuration for crustmesh: it follows
// `new URL('./x.wasm', import.meta.url)` in the package, in builds and in pre-bundled dependencies.
// Only the output folder is the fixture's own.
export default {
  build: { outDir: 'out/vite' },
};
