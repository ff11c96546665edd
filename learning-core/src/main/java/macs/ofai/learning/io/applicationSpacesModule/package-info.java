/**
 * Storing and reading whole ApplicationSpacesModules (spec 3.3.1): the interfaces
 * {@link macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleWriter} and
 * {@link macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleReader}, the
 * factories the RMI {@code ApplicationSpacesModule} uses to find them by its
 * {@code MediatypeWriter}/{@code MediatypeReader} and
 * {@code ApplicationSpacesModuleWriterPackage}/{@code ...ReaderPackage} parameters
 * ({@code DEFAULT} = this package), and the file-system implementations.
 *
 * <p>A module is a folder holding one folder per ApplicationSpace (its ID encoded by
 * {@link macs.ofai.learning.io.internal.FolderNames}), each laid out as described in
 * {@link macs.ofai.learning.io.applicationSpace}. The module's ID is the folder's name.
 *
 * <p><b>Mirroring writes</b> ({@code write}) make the folder hold exactly the module: spaces and
 * sets no longer present are removed. Into a folder that does not exist, the module is written
 * complete into a hidden sibling ({@code .<name>.new-<random>}) and renamed into place at once.
 * Into an existing module folder, every space is first staged (new set folders and object files
 * beside the old ones, made durable); only when all spaces are staged are the staged folders and
 * files renamed into place. A failure while staging (a datum that does not read back, a full
 * disk, a folder that cannot be written) removes what was staged and leaves the stored module
 * exactly as it was. Should the process die during the short rename phase that follows, each set
 * is in its old or its new version, complete, and the next write completes the mirror. Sets
 * stored byte-identically are left alone, so rewriting a large, mostly unchanged module is cheap.
 * An existing folder is only mirrored into when it carries the module marker file
 * {@code .ApplicationSpacesModule} (written by the writer) or holds nothing but folders, so that a
 * wrong location never has its content deleted; a symbolic link only when it leads to a marked
 * folder.
 *
 * <p><b>Whole writes</b> ({@code writeWhole}, the partitioning command's {@code <location>_new})
 * are atomic as a whole: the new module is built complete beside the target under a hidden name,
 * unchanged trajectory files hard-linked rather than copied, made durable, and swapped in by
 * rename — a kill at any moment leaves the old module or the new one, whole (between the two
 * renames the old one is aside, {@code .<name>.old-} or {@code .keep-<random>}, and readers read
 * it in its place). An existing target is refused unless it is a module written by this program
 * (never emptied, a symbolic link never followed), and then refused, kept as a dated backup
 * {@code <name>.backup-<yyyyMMdd-HHmmss>} or replaced, as the caller says
 * ({@link macs.ofai.learning.io.applicationSpacesModule.ExistingModule}). Staging folders of a
 * killed run are removed by the next writer of the same target. {@code beginWhole} splits a whole
 * write in two: the sets are staged on a thread of its own while the caller works on (the
 * partitioning command partitions meanwhile), and {@code finish} adds the spaces' derived objects
 * as they then are and swaps the module in, with the same guarantees.
 *
 * <p><b>Incremental writes</b> ({@code writeTrajectorySet}) persist one TrajectorySet as it
 * arrives, durable on return, through the module's write-ahead journal
 * ({@code <module>/.journal-<n>}, see {@code io.internal.SetJournal}): the set's files are
 * appended to the journal and forced together with the sets other threads add meanwhile (one
 * force acknowledges the batch), then written into the layout (a hidden folder renamed into
 * place) without forcing. A process killed at any moment leaves the layout complete — the set
 * absent (only a hidden folder, which readers skip and the next writer deletes) or complete, a
 * set being replaced readable in its previous version — and after a crash of the whole machine
 * the journal still holds every acknowledged set: the reader takes journaled sets from the
 * journal, and the next writer replays it into the layout. Journals are checkpointed (the layout
 * forced, the journal deleted, or kept as one of at most two spares, {@code .spare-journal-<n>},
 * that later journals reuse: their old records are overwritten, never read) in the background as
 * they grow and before every whole-folder write, which also deletes the spares, so that a module
 * whose writer stopped cleanly has none.
 */
package macs.ofai.learning.io.applicationSpacesModule;
