/**
 * Benchmarks of the learning architecture's RMI modules (spec 3): TrajectorySets per second into
 * the ApplicationSpacesModule over loopback RMI, and the latency from the Threshold-th add to the
 * DSGs being available.
 */
package macs.ofai.bench.modules;
