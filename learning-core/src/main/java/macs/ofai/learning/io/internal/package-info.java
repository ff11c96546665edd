/**
 * Internals of the storage of spec 2.3 shared by the readers and writers: atomic file
 * replacement, the encoding of IDs into folder names, the layout of an ApplicationSpace folder,
 * parallel file I/O and the lookup of storage providers. Not exported by the
 * {@code macs.learning.core} module; no stable API.
 */
package macs.ofai.learning.io.internal;
