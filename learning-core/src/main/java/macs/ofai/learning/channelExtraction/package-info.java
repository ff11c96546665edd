/**
 * Extraction of relevant sensor channels (spec 3.3.4, 5.5): the trajectory IDs that are
 * representative of each partition of an ApplicationSpace, for the outcome (post-application) or
 * for the cues (pre-application). {@link macs.ofai.learning.channelExtraction.GraphChannelExtractor}
 * re-uses the clustering of spec section 5.
 */
package macs.ofai.learning.channelExtraction;
