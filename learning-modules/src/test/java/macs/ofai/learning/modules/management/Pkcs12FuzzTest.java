package macs.ofai.learning.modules.management;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.security.GeneralSecurityException;
import java.security.KeyStore;

import com.code_intelligence.jazzer.junit.FuzzTest;

/**
 * Fuzzes the PKCS12 check of the trust material (issue 28, item 4): {@link Pkcs12#hasMac} reads
 * any bytes without an exception, and a store it says carries a MAC never loads in the JDK with a
 * password it was not made with — a MAC-less store (which loads with any password) is never taken
 * for one with a MAC. The inputs in {@code Pkcs12FuzzTestInputs/storesWithoutMacAreSeen} (a store
 * with a MAC, one without) are replayed in every test run;
 * {@code bin/fuzz Pkcs12FuzzTest#storesWithoutMacAreSeen 10m} fuzzes.
 */
class Pkcs12FuzzTest {

    @FuzzTest(maxDuration = "10m")
    void storesWithoutMacAreSeen(byte[] input) {
        if (!Pkcs12.hasMac(input)) {
            return;
        }
        KeyStore loaded;
        try {
            KeyStore k = KeyStore.getInstance("PKCS12");
            k.load(new ByteArrayInputStream(input), "not the password it was made with".toCharArray());
            loaded = k;
        } catch (IOException | GeneralSecurityException | RuntimeException e) {
            return; // refused by the JDK too: the MAC did not verify, or the bytes are no store
        }
        throw new AssertionError("a store that Pkcs12.hasMac says has a MAC loaded with a wrong password ("
                + loaded.getType() + ", " + input.length + " bytes): it has none the JDK checks");
    }
}
