/**
 * A small streaming XML writer and reader for the storage formats of spec 2.3
 * ({@code trajectory.xml}, the files of Partitioners, ChannelExtractors and EventCharacterisers):
 * {@link macs.ofai.learning.io.xml.XmlOutput} escapes and indents, and refuses what XML 1.0 cannot
 * hold; {@link macs.ofai.learning.io.xml.XmlInput} walks a document over the JDK's StAX parser,
 * never resolves an external entity nor fetches anything, refuses DOCTYPEs other than the one
 * expected, and reports every fault as a {@link macs.ofai.learning.io.StorageException} naming
 * file and line.
 */
package macs.ofai.learning.io.xml;
