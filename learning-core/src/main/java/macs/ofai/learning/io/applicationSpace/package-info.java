/**
 * Storing and reading ApplicationSpaces (spec 2.2.4, 2.3; DESIGN.md section 3): the interfaces
 * {@link macs.ofai.learning.io.applicationSpace.ApplicationSpaceWriter} and
 * {@link macs.ofai.learning.io.applicationSpace.ApplicationSpaceReader}, their factories, and the
 * file-system implementations {@code ApplicationSpaceFileWriter} / {@code ApplicationSpaceFileReader}.
 *
 * <p><b>Layout</b> ({@link macs.ofai.learning.io.internal.SpaceLayout}):
 * <pre>
 * &lt;ApplicationSpace folder&gt;/&lt;TrajectorySet ID&gt;/&lt;GenericTrajectory ID&gt;/trajectory.xml
 * &lt;ApplicationSpace folder&gt;/partitioners/&lt;name&gt;.xml
 * &lt;ApplicationSpace folder&gt;/channelExtractors/&lt;name&gt;.xml
 * &lt;ApplicationSpace folder&gt;/eventCharacterisers/&lt;name&gt;.xml
 * </pre>
 * Every ID and name is a folder or file name through {@link macs.ofai.learning.io.internal.FolderNames}
 * (unsafe characters percent-encoded, nothing can escape its folder). The reserved folders cannot
 * collide with a TrajectorySet: a set whose ID equals {@code partitioners},
 * {@code channelExtractors} or {@code eventCharacterisers} (ignoring case) is stored with its first
 * letter encoded ({@code %70artitioners}) and reads back under its own ID. Names starting with a
 * dot are the writers' own and never an ID. A TrajectorySet's begin and end of application are
 * those of its trajectories. Derived objects are read after the TrajectorySets, with the
 * ApplicationSpace as context.
 *
 * <p><b>Crash safety.</b> A TrajectorySet is written complete into a hidden folder
 * {@code .<set>.new-<random>} beside its final place, made durable, then renamed into place in
 * one atomic step; so a set folder is either absent or complete. Replacing a stored set renames
 * the old folder aside to {@code .<set>.old-<random>} first, renames the new one in, then deletes
 * the old; should the process die between the two renames, readers read the aside folder in its
 * place (the previous complete version) and the next writer puts it back. Sets to be removed are
 * renamed to {@code .<set>.del-<random>} before being deleted, so a half-deleted set is never
 * visible. Derived-object files are replaced atomically. Writing a whole space is one
 * transaction ({@code io.internal.SpaceTransaction}): it first stages every new or changed set and
 * file (a set stored byte-identically is left alone), forces what it staged to the device all at
 * once, and only then renames it in; a failure while staging removes the staged files and leaves
 * what was stored untouched. Single sets written by several threads at once share their forces
 * (group commit, {@code io.internal.GroupCommit}).
 *
 * <p><b>Stored files are never changed in place.</b> Every file is written new under a hidden
 * name and renamed into place (or into a folder that is renamed into place), which gives the name
 * a new inode and leaves any other name of the old inode — a hard link — as it was. That is what
 * lets a writer hard-link a trajectory file that is unchanged since it was read (same file key,
 * size and time, and the trajectory unchanged in memory) instead of writing it again: a module
 * written from one just read (the partitioning command's {@code <location>_new}) costs folders
 * and links, not copies. Where a link cannot be made (another file system) the file is written
 * anew. One process at a time may write a given folder.
 */
package macs.ofai.learning.io.applicationSpace;
