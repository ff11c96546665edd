package macs.ofai.learning.io.channelExtractor;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.io.StoredObjectFormat;

/** The stored form of ChannelExtractors: root element {@code <ChannelExtractor>}, files under {@code channelExtractors/}. */
public final class ChannelExtractorStorage {
    /** The folder of an ApplicationSpace that holds its ChannelExtractors. */
    public static final String FOLDER = "channelExtractors";

    /** The root element name and the writer/reader choice. */
    public static final StoredObjectFormat<ChannelExtractor, ChannelExtractorWriter, ChannelExtractorReader> FORMAT =
            new StoredObjectFormat<>("ChannelExtractor", ChannelExtractor.class, ChannelExtractorWriter.class, ChannelExtractorReader.class);

    private ChannelExtractorStorage() {
    }
}
