// Rollup: node-resolve finds the package, import-meta-assets copies the .wasm files it loads with
// `new URL('./x.wasm', import.meta.url)` and rewrites those URLs.
import { nodeResolve } from '@rollup/plugin-node-resolve';
import { importMetaAssets } from '@web/rollup-plugin-import-meta-assets';

export default {
  input: 'src/main.js',
  output: { dir: 'out/rollup', format: 'es' },
  plugins: [nodeResolve(), importMetaAssets()],
};
