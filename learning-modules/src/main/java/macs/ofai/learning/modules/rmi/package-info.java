/**
 * The Java RMI interfaces of the learning architecture's modules and of its Learning Control's
 * sub-modules (spec 3.1). Every argument and result crosses by value and is Serializable; every
 * endpoint runs with the deserialisation filter of {@link macs.ofai.tools.SerialFilter}.
 */
package macs.ofai.learning.modules.rmi;
