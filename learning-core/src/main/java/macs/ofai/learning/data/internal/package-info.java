/**
 * Internals of the data package shared with the comparators, the characterisation and the
 * storage (spec 2.2): copy-free access to a trajectory's primitive arrays. Not exported by the
 * {@code macs.learning.core} module; no stable API.
 */
package macs.ofai.learning.data.internal;
