/**
 * Writing and reading the learning architecture's data structures (spec 2.3, DESIGN.md section 3):
 * the {@link macs.ofai.learning.io.MediaType media types}, the one exception of storage failures
 * ({@link macs.ofai.learning.io.StorageException}, naming file and line), atomic replacement of
 * files ({@link macs.ofai.learning.io.internal.AtomicFiles}), the encoding of IDs into folder names that
 * cannot escape their folder ({@link macs.ofai.learning.io.internal.FolderNames}), and the common shape of
 * the writers and readers of derived objects (Partitioners, ChannelExtractors,
 * EventCharacterisers) found by {@link java.util.ServiceLoader}. The sub-packages hold the
 * interfaces, factories and file-system implementations per data structure.
 */
package macs.ofai.learning.io;
