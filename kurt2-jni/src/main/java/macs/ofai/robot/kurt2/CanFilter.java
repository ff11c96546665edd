package macs.ofai.robot.kurt2;

/**
 * A receive filter with SocketCAN's meaning ({@code struct can_filter}): a frame passes when
 * {@code (frame.kernelId() & mask) == (id & mask)}, or, for an inverted filter, when it does not.
 * Identifiers and masks carry the kernel's flag bits, so a filter can tell standard from extended
 * and data from remote frames. A socket with several filters passes a frame that any one passes.
 *
 * @param id       the identifier to match, with flag bits
 * @param mask     which bits must match
 * @param inverted pass the frames that do not match ({@code CAN_INV_FILTER})
 */
public record CanFilter(int id, int mask, boolean inverted) {
    /** The kernel's {@code CAN_INV_FILTER} bit in {@code can_id}. */
    public static final int INV_FILTER = 0x20000000;

    /** Exactly one standard identifier (data and remote frames, never extended ones). */
    public static CanFilter standard(int id) {
        return new CanFilter(id & CanFrame.SFF_MASK, CanFrame.SFF_MASK | CanFrame.EFF_FLAG, false);
    }

    /** Exactly one extended identifier. */
    public static CanFilter extended(int id) {
        return new CanFilter((id & CanFrame.EFF_MASK) | CanFrame.EFF_FLAG, CanFrame.EFF_MASK | CanFrame.EFF_FLAG, false);
    }

    /** Standard identifiers whose bits under {@code mask} equal those of {@code id}. */
    public static CanFilter standardMasked(int id, int mask) {
        return new CanFilter(id & CanFrame.SFF_MASK, (mask & CanFrame.SFF_MASK) | CanFrame.EFF_FLAG, false);
    }

    /** This filter, inverted. */
    public CanFilter invert() {
        return new CanFilter(id, mask, !inverted);
    }

    /** Whether a data or remote frame passes this filter (error frames go by the error mask). */
    public boolean matches(CanFrame frame) {
        boolean m = (frame.kernelId() & mask) == (id & mask);
        return m != inverted;
    }

    /** The id word as the kernel takes it (with {@code CAN_INV_FILTER} when inverted). */
    public int kernelId() {
        return inverted ? id | INV_FILTER : id & ~INV_FILTER;
    }
}
