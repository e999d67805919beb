#pragma once
// Counts heap allocations (operator new) between start and stop, for the 0-allocation rule.
namespace libero::test {
void startCountingAllocations();
long stopCountingAllocations();  // the number of allocations since start
}  // namespace libero::test
