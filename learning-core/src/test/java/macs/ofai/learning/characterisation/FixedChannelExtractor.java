package macs.ofai.learning.characterisation;

import java.io.Serial;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.partitioning.Partitioner;

/** A test-only ChannelExtractor with given channels per partition. */
final class FixedChannelExtractor implements ChannelExtractor {
    @Serial
    private static final long serialVersionUID = 1L;

    private final Type type;
    private final int partitions;
    private final Map<Integer, Set<String>> channels;

    FixedChannelExtractor(Type type, int partitions, Map<Integer, Set<String>> channels) {
        this.type = type;
        this.partitions = partitions;
        this.channels = Map.copyOf(channels);
    }

    @Override
    public Type getType() {
        return type;
    }

    @Override
    public void extract(ApplicationSpace space, Partitioner partitioner) {
    }

    @Override
    public int getNumberOfPartitions() {
        return partitions;
    }

    @Override
    public Set<String> getRelevantChannels(int partition) {
        return new TreeSet<>(channels.getOrDefault(partition, Set.of()));
    }
}
