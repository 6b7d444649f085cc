// Internal to the package: importing one of Node's built-ins out of sight of bundlers for the
// browser. The specifier is a function's result, since esbuild and webpack fold `'node:' + 'fs'`
// into a string and then fail to resolve it ("Could not resolve", "UnhandledSchemeError"); the
// comments keep webpack and Vite from treating the import as theirs. tests/bundlers.test.mjs builds
// the package with each.

/** `import('node:' + name)`, as seen by Node only. */
export function importNode<T>(name: string): Promise<T> {
  return import(/* webpackIgnore: true */ /* @vite-ignore */ nodeSpecifier(name)) as Promise<T>;
}

function nodeSpecifier(name: string): string {
  return `node:${name}`;
}
