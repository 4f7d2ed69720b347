import assert from "node:assert/strict";
import { test } from "node:test";

import { RestartPolicy } from "../restart_policy";

test("restarts at most maxRestarts times inside the window", () => {
  let now = 0;
  const policy = new RestartPolicy(3, 1000, () => now);
  const decisions = [0, 10, 20, 30].map((t) => ((now = t), policy.crashed()));
  assert.deepEqual(
    decisions.map((d) => d.restart),
    [true, true, true, false],
  );
  assert.equal(decisions[3].crashes, 4);
});

test("crashes older than the window are forgotten", () => {
  let now = 0;
  const policy = new RestartPolicy(2, 1000, () => now);
  policy.crashed();
  now = 500;
  policy.crashed();
  now = 1600; // the first two are more than 1000 ms old
  assert.deepEqual(policy.crashed(), { restart: true, crashes: 1 });
});

test("a restart the user asks for starts counting afresh", () => {
  let now = 0;
  const policy = new RestartPolicy(1, 1000, () => now);
  policy.crashed();
  assert.equal(policy.crashed().restart, false);
  policy.reset();
  now = 1;
  assert.equal(policy.crashed().restart, true);
});
