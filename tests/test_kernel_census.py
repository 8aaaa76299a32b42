"""benchmarks.gradients.kernel_census: the kernels in an optimised HLO module's loop bodies."""

import jax
import jax.numpy as jnp

from benchmarks.gradients import kernel_census

# A hand-written module: the loop body launches a pad fusion, a multiply fusion and a copy; its
# parameter, tuple plumbing, constant and bitcast launch nothing. The entry is not a loop body.
HLO = """HloModule m

%fused_pad (p: f32[2]) -> f32[4] {
  %p = f32[2]{0} parameter(0)
  %z = f32[] constant(0)
  ROOT %pad = f32[4]{0} pad(f32[2]{0} %p, f32[] %z), padding=1_1
}

%fused_mul (a: f32[4]) -> f32[4] {
  %a = f32[4]{0} parameter(0)
  ROOT %m = f32[4]{0} multiply(f32[4]{0} %a, f32[4]{0} %a)
}

%body (t: (f32[2], f32[4])) -> (f32[2], f32[4]) {
  %t = (f32[2]{0}, f32[4]{0}) parameter(0)
  %x = f32[2]{0} get-tuple-element((f32[2]{0}, f32[4]{0}) %t), index=0
  %c = f32[] constant(1)
  %f = f32[4]{0} fusion(f32[2]{0} %x), kind=kLoop, calls=%fused_pad
  %g = f32[4]{0} fusion(f32[4]{0} %f), kind=kLoop, calls=%fused_mul
  %b = f32[4]{0} bitcast(f32[4]{0} %g)
  %y = f32[2]{0} copy(f32[2]{0} %x)
  ROOT %r = (f32[2]{0}, f32[4]{0}) tuple(f32[2]{0} %y, f32[4]{0} %b)
}

%cond (t: (f32[2], f32[4])) -> pred[] {
  %t = (f32[2]{0}, f32[4]{0}) parameter(0)
  ROOT %k = pred[] constant(false)
}

ENTRY %main (x: (f32[2], f32[4])) -> (f32[2], f32[4]) {
  %x = (f32[2]{0}, f32[4]{0}) parameter(0)
  %w = f32[4]{0} copy(f32[4]{0} %x)
  ROOT %l = (f32[2]{0}, f32[4]{0}) while((f32[2]{0}, f32[4]{0}) %x), condition=%cond, body=%body
}
"""


def test_census_of_a_hand_written_module():
    assert kernel_census(HLO) == [{"fusion:pad": 1, "fusion:multiply": 1, "copy": 1}]


def test_census_of_a_compiled_loop_finds_one_body_with_kernels():
    def f(x):
        return jax.lax.fori_loop(0, 5, lambda i, v: jnp.sin(v)[::-1] * v + i, x)

    census = kernel_census(jax.jit(f).lower(jnp.ones(8)).compile().as_text())
    assert len(census) == 1 and census[0].total() >= 1
