// chain_fk.inc on FloatBatch<kChainLanes>: the types and helpers it needs
// for a batch of kChainLanes configurations (q[j * kChainLanes + lane]),
// then its functions. Include inside a Highway per-target section, in a
// namespace of its own that defines kChainLanes first
// (robots/kinematics-inl.h at kBatchWidth, robots/kinematics_pair-inl.h at
// twice that).
using Real = FloatBatch<kChainLanes>;
HWY_INLINE Real K(float v) { return Real::Broadcast(v); }
HWY_INLINE Real LoadDof(const float* q, int dof) { return Real::Load(q + dof * kChainLanes); }
HWY_INLINE void SinCosR(const Real& x, Real* s, Real* c) { SinCos(x, s, c); }
#define CHAIN_INLINE HWY_INLINE
#include "robots/internal/chain_fk.inc"
#undef CHAIN_INLINE
