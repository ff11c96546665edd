/**
 * Storing and reading ChannelExtractors (spec 2.3 and 3.3.4): the interfaces {@link macs.ofai.learning.io.channelExtractor.ChannelExtractorWriter}
 * and {@link macs.ofai.learning.io.channelExtractor.ChannelExtractorReader}, implemented per ChannelExtractor class (e.g.
 * the writers and readers of the channel extractors) and registered in {@code META-INF/services}, and the factories that pick them: the
 * writer by the object's class, the reader by the class name in attribute {@code class} of the
 * stored root element {@code <ChannelExtractor>}. An ApplicationSpace keeps its ChannelExtractors in
 * {@code <ApplicationSpace folder>/channelExtractors/<name>.xml}.
 */
package macs.ofai.learning.io.channelExtractor;
