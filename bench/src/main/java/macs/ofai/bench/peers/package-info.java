/**
 * The project's side of the peer comparison {@code bench/peers/run.sh} (DESIGN.md section 12:
 * speed measured beside the peer a user would pick, as a ratio): the area and correlation kernels
 * over all pairs and single linkage, on the data files the peers read.
 */
package macs.ofai.bench.peers;
