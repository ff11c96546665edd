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
 * <p><b>Whole-module writes</b> mirror the module: spaces and sets no longer present are removed.
 * Into a folder that does not exist, the module is written complete into a hidden sibling
 * ({@code .<name>.new-<random>}) and renamed into place at once. Into an existing module folder,
 * every space is first staged (new set folders and object files beside the old ones, see
 * {@link macs.ofai.learning.io.applicationSpace.ApplicationSpaceFileWriter#stage}); only when all
 * spaces are staged are the staged folders and files renamed into place. A failure while staging
 * (a datum that does not read back, a full disk, a folder that cannot be written) removes what was
 * staged and leaves the stored module exactly as it was. Should the process die during the short
 * rename phase that follows, each set is in its old or its new version, complete, and the next
 * write completes the mirror. Sets stored byte-identically are left alone, so rewriting a large,
 * mostly unchanged module is cheap. An existing folder is only mirrored into
 * when it carries the module marker file {@code .ApplicationSpacesModule} (written by the writer)
 * or holds nothing but folders, so that a wrong location never has its content deleted.
 *
 * <p><b>Incremental writes</b> ({@code writeTrajectorySet}) persist one TrajectorySet as it
 * arrives: written complete into a hidden folder, forced to the device, renamed into place, the
 * space folder forced — durable on return. A process killed at any moment leaves the set either
 * invisible (only a hidden folder, which readers skip and the next writer deletes) or complete;
 * a set being replaced stays readable in its previous version. Readers therefore read a module
 * folder holding incrementally written sets cleanly at any time after a crash.
 */
package macs.ofai.learning.io.applicationSpacesModule;
