/**
 * Partitioning of ApplicationSpaces (spec 3.3.2, 5.1–5.4): the
 * {@link macs.ofai.learning.partitioning.Partitioner} interface, the
 * {@link macs.ofai.learning.partitioning.GraphPartitioner} of spec section 5 with its dependency
 * graph and Dependency Sub-Graphs, and {@link macs.ofai.learning.partitioning.PartitioningJob}, the
 * command of spec 5.4.
 */
package macs.ofai.learning.partitioning;
