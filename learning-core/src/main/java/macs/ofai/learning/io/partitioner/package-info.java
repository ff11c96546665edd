/**
 * Storing and reading Partitioners (spec 2.3 and 3.3.2): the interfaces {@link macs.ofai.learning.io.partitioner.PartitionerWriter}
 * and {@link macs.ofai.learning.io.partitioner.PartitionerReader}, implemented per Partitioner class (e.g.
 * GraphPartitionerWriter and GraphPartitionerReader) and registered in {@code META-INF/services}, and the factories that pick them: the
 * writer by the object's class, the reader by the class name in attribute {@code class} of the
 * stored root element {@code <Partitioner>}. An ApplicationSpace keeps its Partitioners in
 * {@code <ApplicationSpace folder>/partitioners/<name>.xml}.
 */
package macs.ofai.learning.io.partitioner;
