# Hardening tests (docs/hardening.md): the bad-input matrix of confocal-render, determinism and
# concurrency of the ray caster, abort latency, memory bounds.
