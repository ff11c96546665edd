/**
 * Throughput of the storage layer (spec 2.3, DESIGN.md section 12: "Trajectory XML read at 100 MB/s
 * or more a core"): reading and writing {@code trajectory.xml} in memory and through files.
 */
package macs.ofai.bench.io;
