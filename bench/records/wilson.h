// Wilson score interval for a binomial success rate.
#ifndef FORESIGHT_BENCH_RECORDS_WILSON_H_
#define FORESIGHT_BENCH_RECORDS_WILSON_H_

namespace foresight {

struct Interval {
  double low = 0.0;
  double high = 1.0;
};

// The Wilson interval of `successes` out of `trials` at normal quantile z (1.96 = 95%), as
// fractions in [0, 1]. trials = 0 gives [0, 1]. Throws foresight::Error unless
// 0 <= successes <= trials.
Interval WilsonInterval(long long successes, long long trials, double z = 1.959963984540054);

}  // namespace foresight

#endif  // FORESIGHT_BENCH_RECORDS_WILSON_H_
