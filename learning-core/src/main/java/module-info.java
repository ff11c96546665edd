/**
 * The learning core of the MACS affordance-learning architecture (spec 2, 5): data, storage,
 * comparison, clustering, partitioning, channel extraction and event characterisation. Exports
 * the API and SPI packages only; {@code io.internal} (atomic files, folder names, parallel I/O,
 * storage providers) and {@code data.internal} (copy-free trajectory arrays) stay inside. Built-in
 * data types, comparators, readers and writers are provided as services (also listed in
 * {@code META-INF/services} for the class path).
 */
module macs.learning.core {
    requires java.xml;
    // the vector kernels; the scalar ones run where the module is absent (same results)
    requires static jdk.incubator.vector;

    exports macs.ofai.learning.channelExtraction;
    exports macs.ofai.learning.characterisation;
    exports macs.ofai.learning.command;
    exports macs.ofai.learning.clustering;
    exports macs.ofai.learning.comparison;
    exports macs.ofai.learning.data;
    exports macs.ofai.learning.data.types;
    exports macs.ofai.learning.io;
    exports macs.ofai.learning.io.applicationSpace;
    exports macs.ofai.learning.io.applicationSpacesModule;
    exports macs.ofai.learning.io.channelExtractor;
    exports macs.ofai.learning.io.eventCharacteriser;
    exports macs.ofai.learning.io.partitioner;
    exports macs.ofai.learning.io.trajectory;
    exports macs.ofai.learning.io.xml;
    exports macs.ofai.learning.parameters;
    exports macs.ofai.learning.partitioning;

    uses macs.ofai.learning.comparison.Comparator;
    uses macs.ofai.learning.data.types.DataTypeProvider;
    uses macs.ofai.learning.io.applicationSpace.ApplicationSpaceReader;
    uses macs.ofai.learning.io.applicationSpace.ApplicationSpaceWriter;
    uses macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleReader;
    uses macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleWriter;
    uses macs.ofai.learning.io.channelExtractor.ChannelExtractorReader;
    uses macs.ofai.learning.io.channelExtractor.ChannelExtractorWriter;
    uses macs.ofai.learning.io.eventCharacteriser.EventCharacteriserReader;
    uses macs.ofai.learning.io.eventCharacteriser.EventCharacteriserWriter;
    uses macs.ofai.learning.io.partitioner.PartitionerReader;
    uses macs.ofai.learning.io.partitioner.PartitionerWriter;
    uses macs.ofai.learning.io.trajectory.TrajectoryReader;
    uses macs.ofai.learning.io.trajectory.TrajectoryWriter;

    provides macs.ofai.learning.comparison.Comparator with
            macs.ofai.learning.comparison.ComparatorDoubleArea,
            macs.ofai.learning.comparison.ComparatorDoubleCorrelation,
            macs.ofai.learning.comparison.ComparatorIndex,
            macs.ofai.learning.comparison.ComparatorAction,
            macs.ofai.learning.comparison.ComparatorColorBlob,
            macs.ofai.learning.comparison.ComparatorPoint2dFeature;
    provides macs.ofai.learning.data.types.DataTypeProvider with
            macs.ofai.learning.data.types.BuiltInDataTypes;
    provides macs.ofai.learning.io.applicationSpace.ApplicationSpaceReader with
            macs.ofai.learning.io.applicationSpace.ApplicationSpaceFileReader;
    provides macs.ofai.learning.io.applicationSpace.ApplicationSpaceWriter with
            macs.ofai.learning.io.applicationSpace.ApplicationSpaceFileWriter;
    provides macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleReader with
            macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileReader;
    provides macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleWriter with
            macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileWriter;
    provides macs.ofai.learning.io.channelExtractor.ChannelExtractorReader with
            macs.ofai.learning.io.channelExtractor.GraphChannelExtractorReader;
    provides macs.ofai.learning.io.channelExtractor.ChannelExtractorWriter with
            macs.ofai.learning.io.channelExtractor.GraphChannelExtractorWriter;
    provides macs.ofai.learning.io.eventCharacteriser.EventCharacteriserReader with
            macs.ofai.learning.io.eventCharacteriser.PrototypeEventCharacteriserReader,
            macs.ofai.learning.io.eventCharacteriser.NeuralNetworkEventCharacteriserReader;
    provides macs.ofai.learning.io.eventCharacteriser.EventCharacteriserWriter with
            macs.ofai.learning.io.eventCharacteriser.PrototypeEventCharacteriserWriter,
            macs.ofai.learning.io.eventCharacteriser.NeuralNetworkEventCharacteriserWriter;
    provides macs.ofai.learning.io.partitioner.PartitionerReader with
            macs.ofai.learning.io.partitioner.GraphPartitionerReader;
    provides macs.ofai.learning.io.partitioner.PartitionerWriter with
            macs.ofai.learning.io.partitioner.GraphPartitionerWriter;
    provides macs.ofai.learning.io.trajectory.TrajectoryReader with
            macs.ofai.learning.io.trajectory.GenericTrajectoryXMLFileReader;
    provides macs.ofai.learning.io.trajectory.TrajectoryWriter with
            macs.ofai.learning.io.trajectory.GenericTrajectoryXMLFileWriter;
}
