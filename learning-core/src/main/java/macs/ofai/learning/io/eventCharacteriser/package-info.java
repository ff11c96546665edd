/**
 * Storing and reading EventCharacterisers (spec 2.3 and 3.1): the interfaces {@link macs.ofai.learning.io.eventCharacteriser.EventCharacteriserWriter}
 * and {@link macs.ofai.learning.io.eventCharacteriser.EventCharacteriserReader}, implemented per EventCharacteriser class (e.g.
 * the writers and readers of the event characterisers) and registered in {@code META-INF/services}, and the factories that pick them: the
 * writer by the object's class, the reader by the class name in attribute {@code class} of the
 * stored root element {@code <EventCharacteriser>}. An ApplicationSpace keeps its EventCharacterisers in
 * {@code <ApplicationSpace folder>/eventCharacterisers/<name>.xml}.
 */
package macs.ofai.learning.io.eventCharacteriser;
