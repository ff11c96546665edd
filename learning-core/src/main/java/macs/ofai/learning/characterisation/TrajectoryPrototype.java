package macs.ofai.learning.characterisation;

import java.io.Serializable;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;

/**
 * The prototype of one channel (trajectory ID) in one partition and one part (spec 4.2): what the
 * members' trajectories of that channel look like on the relative time axis of that part, and how
 * far a new trajectory lies from it.
 */
public sealed interface TrajectoryPrototype extends Serializable permits NumericPrototype, CategoricalPrototype {

    /** The partition described. */
    int partition();

    /** The trajectory ID described. */
    String channel();

    /** The part of each trajectory described: PRE (the cue) or POST (the outcome). */
    Part part();

    /** The canonical name of the channel's data type. */
    String dataType();

    /** The number of member trajectories the prototype was made of. */
    int n();

    /** The number of points on the relative time axis. */
    int points();

    /**
     * How far {@code trajectory} (the whole trajectory; {@link #part()} is applied here) lies from
     * this prototype; 0 where it matches it exactly. Never NaN.
     *
     * @throws EventCharacterisationException if its ID or data type differ from the prototype's,
     *                                        or its part has no sample
     */
    double distance(GenericTrajectory<?> trajectory);

    /** The part of {@code t} this prototype describes, checked against ID and type. */
    default GenericTrajectory<?> checkedPart(GenericTrajectory<?> t) {
        if (!t.getID().equals(channel())) {
            throw new EventCharacterisationException("trajectory '" + t.getID() + "' compared with the prototype of '"
                    + channel() + "'");
        }
        if (!t.getType().getCanonicalName().equals(dataType())) {
            throw new EventCharacterisationException("trajectory '" + t.getID() + "' holds "
                    + t.getType().getCanonicalName() + " but its prototype " + dataType());
        }
        GenericTrajectory<?> p = part().select(t);
        if (p.isEmpty()) {
            throw new EventCharacterisationException("trajectory '" + t.getID() + "' has no samples in part " + part());
        }
        return p;
    }
}
