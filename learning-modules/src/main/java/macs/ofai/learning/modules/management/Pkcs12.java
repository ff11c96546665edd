package macs.ofai.learning.modules.management;

/**
 * What a PKCS12 file's outer structure says (RFC 7292, section 4): {@code PFX ::= SEQUENCE {
 * version INTEGER, authSafe ContentInfo, macData MacData OPTIONAL }}. The JDK loads a PFX without
 * {@code macData} with any password (its certificates are not encrypted either), so a trust store
 * without one proves nothing about who wrote it.
 */
final class Pkcs12 {

    private Pkcs12() {
    }

    /** Whether {@code der} is a PFX whose {@code macData} is present; false for anything else. */
    static boolean hasMac(byte[] der) {
        try {
            int[] outer = header(der, 0, 0x30);
            int end = outer[0] + outer[1];
            if (end > der.length) {
                return false;
            }
            int[] version = header(der, outer[0], 0x02);
            int[] authSafe = header(der, version[0] + version[1], 0x30);
            int next = authSafe[0] + authSafe[1];
            if (next >= end) {
                return false;
            }
            int[] mac = header(der, next, 0x30);
            return mac[0] + mac[1] <= end && mac[1] > 0;
        } catch (IllegalArgumentException e) {
            return false;
        }
    }

    /**
     * The DER element at {@code at} with tag {@code tag}: {where its content begins, its length}.
     *
     * @throws IllegalArgumentException where there is no such element (another tag, a length past
     *         the end, the indefinite form)
     */
    private static int[] header(byte[] der, int at, int tag) {
        if (at + 2 > der.length || (der[at] & 0xff) != tag) {
            throw new IllegalArgumentException("no element of tag " + tag + " at " + at);
        }
        int first = der[at + 1] & 0xff;
        int pos = at + 2;
        long length;
        if (first < 0x80) {
            length = first;
        } else {
            int n = first & 0x7f;
            if (n == 0 || n > 4 || pos + n > der.length) {
                throw new IllegalArgumentException("bad length at " + at);
            }
            length = 0;
            for (int i = 0; i < n; i++) {
                length = (length << 8) | (der[pos++] & 0xff);
            }
        }
        if (pos + length > der.length) {
            throw new IllegalArgumentException("length past the end at " + at);
        }
        return new int[] {pos, (int) length};
    }
}
