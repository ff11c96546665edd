/**
 * Event characterisation (spec 3.1, EventCharacterisationModuleInterface; spec 4.2): describes the
 * cue (pre-application) and outcome (post-application) events of each partition of an
 * ApplicationSpace on its relevant channels, by trajectory prototypes
 * ({@link macs.ofai.learning.characterisation.PrototypeEventCharacteriser}: mean and spread, or mode
 * and frequency, on the relative time axis) and by a neural network that predicts the outcome
 * partition from the cue phase
 * ({@link macs.ofai.learning.characterisation.NeuralNetworkEventCharacteriser}, after D5.3.2 section
 * 4.2.3). Characterisers are Serializable and stored through the
 * {@link macs.ofai.learning.io.eventCharacteriser} readers and writers.
 */
package macs.ofai.learning.characterisation;
