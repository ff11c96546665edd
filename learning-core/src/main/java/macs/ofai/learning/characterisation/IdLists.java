package macs.ofai.learning.characterisation;

import java.util.List;

/** Lists of TrajectorySet IDs in notes and messages, kept to a readable length. */
final class IdLists {
    private static final int SHOWN = 10;

    private IdLists() {
    }

    /** "[a, b, c]", or the first ten and "and 37 more". */
    static String abbreviate(List<String> ids) {
        return ids.size() <= SHOWN ? ids.toString() : ids.subList(0, SHOWN) + " and " + (ids.size() - SHOWN) + " more";
    }
}
