// webpack 5: `new URL('./x.wasm', import.meta.url)` is an asset out of the box.
import { resolve } from 'node:path';

export default {
  mode: 'production',
  entry: './src/main.js',
  output: { path: resolve('out/webpack'), filename: 'main.js' },
  // The .wasm is larger than webpack's recommended asset size: keep the hints for the JavaScript.
  performance: { assetFilter: (file) => !file.endsWith('.wasm') },
};
