// Internal to the package: the call guard of a wasm-bindgen glue module, for the full module
// (web/src/raw.ts) and the small one of 'crustmesh/delaunay' (web/src/delaunay-entry.ts) alike,
// each with its own instance counter. Every call into wasm (functions, constructors, methods,
// getters) goes through `guarded`, so no public function can leak a `WebAssembly.RuntimeError`:
//
// - A Rust panic is a bug (bad input is an `Error` from Rust), but with panic = abort it traps the
//   instance, which may leave its memory inconsistent (a `RefCell` still borrowed, the shadow stack
//   pointer not restored). The guard reads the message the panic hook recorded
//   (`__crustmesh_take_panic`), re-instantiates the same compiled module (`__wbg_reset_state`, from
//   wasm-bindgen's --experimental-reset-state-function: scripts/build.sh), and throws a plain
//   `Error`: "crustmesh: internal error: <message>; the module was restarted". The next call runs
//   on a fresh instance.
// - A call made from inside wasm (a `size` callback calling the package) only records the trap;
//   the outermost call restarts, once the stack holds no frame of the old instance.
// - Objects of the old instance (a Refiner, a Scene, a FeatureSize...) cannot be used again: their
//   methods throw a plain `Error` saying so, `free()` forgets them without touching the new
//   instance, and their finalizers are skipped by wasm-bindgen (each object records its instance).

/** What the guard needs of a glue module (both crates export these). */
export interface GuardableGlue {
  __crustmesh_take_panic(): string | undefined;
  __wbg_reset_state(): void;
}

/** A glue module with every call guarded, and its restart count. */
export interface Guarded<G> {
  /** The raw bindings, every call guarded. */
  raw: G;
  /** How many times this module was restarted after an internal error. */
  restarts(): number;
}

const STALE = 'Invalid stale object from previous Wasm instance';

type AnyFunction = (...args: unknown[]) => unknown;

interface RawObject {
  __wbg_ptr: number;
  __wbg_inst?: number;
  __destroy_into_raw(): number;
}

function isClass(v: unknown): boolean {
  return typeof v === 'function' && /^class\b/.test(Function.prototype.toString.call(v));
}

/** Wraps every export of `glue` in the call guard of this glue's own instances. */
export function guardGlue<G extends GuardableGlue>(glue: G): Guarded<G> {
  let depth = 0;
  let trap: WebAssembly.RuntimeError | null = null;
  // wasm-bindgen numbers its instances from 0; only `restart` below makes new ones.
  let instance = 0;

  function restart(cause: WebAssembly.RuntimeError): Error {
    let message: string;
    try {
      message = glue.__crustmesh_take_panic() ?? `${cause.message} (a trap without a panic message)`;
    } catch {
      message = `${cause.message} (the panic message could not be read)`;
    }
    glue.__wbg_reset_state();
    instance++;
    return new Error(`crustmesh: internal error: ${message}; the module was restarted`, { cause });
  }

  /** Runs `f`, a call into wasm, turning a trap into a plain `Error` and restarting the module. */
  function guarded<R>(f: () => R): R {
    depth++;
    try {
      return f();
    } catch (e) {
      if (e instanceof WebAssembly.RuntimeError) {
        trap ??= e;
      } else if (e instanceof Error && e.message === STALE) {
        throw new Error(
          'crustmesh: this object belongs to a module instance that was restarted after an internal error; create it again',
        );
      }
      throw e;
    } finally {
      depth--;
      if (depth === 0 && trap !== null) {
        const cause = trap;
        trap = null;
        // Also overrides a result returned after a nested trap: it came from a broken instance.
        // eslint-disable-next-line no-unsafe-finally
        throw restart(cause);
      }
    }
  }

  function wrap(f: AnyFunction): AnyFunction {
    return function (this: unknown, ...args: unknown[]) {
      return guarded(() => f.apply(this, args));
    };
  }

  /** Patches a binding class in place: every method and accessor guarded; `free()` of an object of
   * an old instance only forgets it (wasm-bindgen's own `free` would free its pointer in the new
   * instance). The constructor is guarded by a Proxy (`instanceof` and statics keep working). */
  function wrapClass<C extends abstract new (...args: never[]) => unknown>(cls: C): C {
    const proto = cls.prototype as Record<string | symbol, unknown>;
    for (const key of Object.getOwnPropertyNames(proto)) {
      if (key === 'constructor' || key === '__destroy_into_raw') continue;
      const d = Object.getOwnPropertyDescriptor(proto, key)!;
      if (key === 'free' && typeof d.value === 'function') {
        const free = d.value as AnyFunction;
        proto.free = function (this: RawObject) {
          if (this.__wbg_inst !== undefined && this.__wbg_inst !== instance) {
            this.__destroy_into_raw();
            return;
          }
          return guarded(() => free.call(this));
        };
      } else if (typeof d.value === 'function') {
        proto[key] = wrap(d.value as AnyFunction);
      } else if (d.get || d.set) {
        Object.defineProperty(proto, key, {
          ...d,
          get: d.get && wrap(d.get as AnyFunction),
          set: d.set && wrap(d.set as AnyFunction),
        });
      }
    }
    const dispose = (Symbol as { dispose?: symbol }).dispose; // `using` calls the guarded free too
    if (dispose !== undefined && dispose in proto) proto[dispose] = proto.free;
    return new Proxy(cls, {
      construct: (target, args, newTarget) => guarded(() => Reflect.construct(target, args, newTarget)),
    });
  }

  const entries = Object.entries(glue).map(([name, value]) => {
    if (name === 'default' || name === 'initSync' || name === '__wbg_reset_state') return [name, value];
    if (isClass(value)) return [name, wrapClass(value as abstract new (...args: never[]) => unknown)];
    if (typeof value === 'function') return [name, wrap(value as AnyFunction)];
    return [name, value];
  });

  return { raw: Object.freeze(Object.fromEntries(entries)) as G, restarts: () => instance };
}
