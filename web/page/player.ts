// The play / pause loop the step-by-step lessons share: `rate()` steps per second, several per
// frame when fast, driven by requestAnimationFrame, stopped when `canPlay()` says the end is reached.

export interface PlayerOptions {
  /** Steps per second (read every frame, so a slider can change it while playing). */
  rate: () => number;
  /** Performs n steps (n >= 1). */
  advance: (n: number) => void;
  /** Whether there is anything left to play. */
  canPlay: () => boolean;
  /** Whether the first step comes at once when play is pressed (default false: after 1/rate s). */
  immediate?: boolean;
}

export class Player {
  #options: PlayerOptions;
  #button: HTMLButtonElement | null = null;
  #raf = 0;
  #last = 0;
  #due = 0;
  playing = false;

  constructor(options: PlayerOptions) {
    this.#options = options;
  }

  /** The play / pause button whose label follows the state. */
  attach(button: HTMLButtonElement): HTMLButtonElement {
    this.#button = button;
    return button;
  }

  set(on: boolean): void {
    this.playing = on && this.#options.canPlay();
    if (this.#button) this.#button.textContent = this.playing ? 'pause' : 'play';
    [this.#last, this.#due] = [0, this.#options.immediate ? 1 : 0];
    if (this.playing && !this.#raf) this.#raf = requestAnimationFrame(this.#tick);
  }

  toggle(): void {
    this.set(!this.playing);
  }

  /** Stops for good (the lesson's unmount). */
  stop(): void {
    this.playing = false;
    if (this.#raf) cancelAnimationFrame(this.#raf);
    this.#raf = 0;
  }

  #tick = (now: number): void => {
    this.#raf = 0;
    if (!this.playing) return;
    if (this.#last) this.#due += ((now - this.#last) / 1000) * this.#options.rate();
    this.#last = now;
    const n = Math.floor(this.#due);
    this.#due -= n;
    if (n > 0) this.#options.advance(n);
    if (!this.#options.canPlay()) this.set(false);
    else this.#raf = requestAnimationFrame(this.#tick);
  };
}
