/**
 * Internals of the storage of spec 2.3 shared by the readers and writers: atomic file
 * replacement ({@code AtomicFiles}), the encoding of IDs into folder names ({@code FolderNames})
 * and the layout of an ApplicationSpace folder ({@code SpaceLayout}), the transaction of a
 * whole-space write ({@code SpaceTransaction}), the writing of one set folder with hard links to
 * unchanged files ({@code SetFolderWriter}, {@code StoredFile}), forcing many files at once
 * ({@code Forces}), group commit ({@code GroupCommit}) and the write-ahead journal of single-set
 * writes ({@code SetJournal}), the atomic swap of a whole module folder ({@code ModuleSwap}), the
 * in-process coordination of writers of one folder ({@code FolderLocks}), parallel file I/O and
 * the lookup of storage providers. Not exported by the {@code macs.learning.core} module; no
 * stable API.
 */
package macs.ofai.learning.io.internal;
