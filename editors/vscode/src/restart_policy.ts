// Bounded restarts: a server that crashes is restarted, but not more than `maxRestarts` times
// within `windowMs`; past that the extension stops trying and says so, because a server that
// crashes on every start would otherwise loop forever. Pure, with an injected clock.
export interface RestartDecision {
  restart: boolean;
  crashes: number; // crashes inside the window, this one included
}

export class RestartPolicy {
  private crashes: number[] = [];

  constructor(
    readonly maxRestarts = 4,
    readonly windowMs = 3 * 60 * 1000,
    private readonly now: () => number = Date.now,
  ) {}

  crashed(): RestartDecision {
    const t = this.now();
    this.crashes = this.crashes.filter((c) => t - c < this.windowMs);
    this.crashes.push(t);
    return { restart: this.crashes.length <= this.maxRestarts, crashes: this.crashes.length };
  }

  // A restart the user asked for starts a fresh count.
  reset(): void {
    this.crashes = [];
  }
}
