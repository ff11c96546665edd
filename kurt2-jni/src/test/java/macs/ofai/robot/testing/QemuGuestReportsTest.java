package macs.ofai.robot.testing;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The guest's verdict is read from the console runner's XML reports, which name each failure. */
class QemuGuestReportsTest {

    @Test
    void countsPassedFailedAndErroredCasesAndLeavesSkippedOut(@TempDir Path reports) throws Exception {
        Files.writeString(reports.resolve("TEST-junit-jupiter.xml"), """
                <?xml version="1.0" encoding="UTF-8"?>
                <testsuite name="JUnit Jupiter" tests="5" skipped="1" failures="1" errors="1">
                <testcase name="a()" classname="x.ATest" time="0.1"/>
                <testcase name="b()" classname="x.ATest" time="0.1"><system-out>fine</system-out></testcase>
                <testcase name="c()" classname="x.BTest"><failure message="expected: &lt;1&gt; but was: &lt;2&gt;&#10;second line" type="AssertionFailedError">trace</failure></testcase>
                <testcase name="d()" classname="x.BTest"><error type="java.io.IOException">java.io.IOException: gone
                  at x.BTest.d</error></testcase>
                <testcase name="e()" classname="x.BTest"><skipped message="not here"/></testcase>
                </testsuite>
                """);
        Files.writeString(reports.resolve("TEST-junit-vintage.xml"), """
                <?xml version="1.0" encoding="UTF-8"?>
                <testsuite name="JUnit Vintage" tests="0" skipped="0" failures="0" errors="0"/>
                """);
        Files.writeString(reports.resolve("notes.txt"), "<not xml");
        QemuGuest.Result r = QemuGuest.fromReports(reports, "log");
        assertEquals(2, r.succeeded());
        assertEquals(2, r.failed());
        assertEquals(List.of("  x.BTest.c(): expected: <1> but was: <2>", "  x.BTest.d(): java.io.IOException: gone"), r.failures());
        assertEquals("log", r.log());
    }

    @Test
    void aBrokenReportIsNamed(@TempDir Path reports) throws Exception {
        Files.writeString(reports.resolve("TEST-junit-jupiter.xml"), "<testsuite><testcase name=\"a\"");
        AssertionError e = assertThrows(AssertionError.class, () -> QemuGuest.fromReports(reports, ""));
        assertTrue(e.getMessage().contains("TEST-junit-jupiter.xml") && e.getMessage().contains("not well-formed"), e.getMessage());
    }

    @Test
    void noReportsMeansNoTests(@TempDir Path reports) throws Exception {
        QemuGuest.Result r = QemuGuest.fromReports(reports, "");
        assertEquals(0, r.succeeded() + r.failed());
    }
}
